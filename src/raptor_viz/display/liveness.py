"""Liveness: which parts of the display have stopped, and what the operator loses. No ROS.

Every raptor_viz node reports on /diagnostics every report_period_s (nodes.reporting).
A part not heard for silent_after_s is *silent*: dead (killed, crashed) or hung (stopped,
deadlocked). Its last words - "OK", "live, calibrated", its latched markers - prove
nothing any more, so a watcher in another process names it in the operator's words,
with what is lost ("CLEARANCE NOT CHECKED: raptor_clearance silent for 3.2 s"):
raptor_watch in rviz and on /diagnostics, the console in its banner; raptor_watch
itself is watched by raptor_health_markers and the console (docs/reliability.md).

A part the launch started that has not reported yet is *starting* for start_grace_s
after the watcher's start: WARN, as a link that has received nothing yet (the severity
table's "nothing received yet"), then silent.

A part that is heard but says it stopped (its "Stopped" status: it exited its work for
bad data and stays down rather than respawning, nodes.reporting.stay_down) is named the
same way, with its reason.

tf is a part of its own: the newest pose on tf older than the newest joint state by more
than tf_lag_s means the tf publisher hangs (its diagnostics may still come) or is one
that sends none (robot_state_publisher): the arm drawn is not the arm now.

Every silence is ERROR in the severity table (link.severity): what the operator relies
on has stopped, as a stopped recording has.
"""
import collections
import math
import time

from raptor_viz.display import health_markers
from raptor_viz.link import causes, severity
from raptor_viz.model import data_files

Settings = collections.namedtuple(
    "Settings", "report_period_s silent_after_s start_grace_s check_rate_hz tf_lag_s "
    "marker_lifetime_s")

#: The status a part that stays down sends (nodes.reporting.stay_down).
STOPPED_TASK = "Stopped"
#: The reason of a part not heard yet within the start's grace.
STARTING = "starting"


def load(path=None):
    """Settings of config/raptor/liveness.yaml (or path), checked on load."""
    document = data_files.load_yaml("liveness.yaml", path=path)["liveness"]
    return Settings(**{field: float(document[field]) for field in Settings._fields})


Part = collections.namedtuple("Part", "title loss")
Part.__doc__ = """What the operator loses when a node is silent: title, in capitals, for
the 3D view and the banner; loss, in a few words, for the details."""

#: Every raptor_viz node, by its launch name. A node of another name that reports as one
#: of these ("ns/raptor_clearance") is the same part.
PARTS = collections.OrderedDict([
    (causes.SERIAL_NODE, Part("POSE NOT CURRENT", "no pose and no health report from the arm")),
    ("raptor_state_publisher", Part("POSE NOT CURRENT",
                                    "tf is not updated: the arm drawn is not the arm now")),
    ("raptor_health_markers", Part("WARNINGS NOT DRAWN",
                                   "the 3D view draws no health warnings")),
    ("raptor_clearance", Part("CLEARANCE NOT CHECKED",
                              "no clearance is computed: a contact would not be shown")),
    ("raptor_preview", Part("PREVIEW STOPPED",
                            "targets are not answered; the preview shown is old")),
    ("raptor_preview_state_publisher", Part("PREVIEW STOPPED",
                                            "the preview arm is not updated")),
    ("raptor_command_state_publisher", Part("COMMAND NOT CURRENT",
                                            "the master arm's command is not drawn")),
    ("raptor_camera", Part("CAMERA STOPPED", "the picture is not updated")),
    ("raptor_tracer", Part("TRACE STOPPED", "the tool's trace is not drawn")),
    ("raptor_watch", Part("PARTS NOT WATCHED",
                          "a part that stops is not named in the 3D view")),
])
TF = "tf"
TF_PART = Part("POSE NOT CURRENT", "the arm drawn is not the arm now")
#: Parts remembered at most: a flood of statuses of made-up node names grows nothing.
MAX_PARTS = 50

Silence = collections.namedtuple("Silence", "node seconds reason level text title")
Silence.__new__.__defaults__ = (None,)
Silence.__doc__ = """A part that has stopped: node (its name, or TF), seconds (since its
last report; NaN when it reports but stopped), reason (why, in words), level (ERROR),
text (the line the views show), title (None: its part's, part_of(node).title)."""

#: A source status (raptor_state_publisher's "Sources", display.one_source) at ERROR:
#: two publishers on its joint states. Shown by the watchers as a fault of its own.
SOURCES_TASK = "Sources"
TWO_SOURCES = "TWO SOURCES"


def title_of(silence):
    """The title the views give a Silence."""
    return silence.title or part_of(silence.node).title


def node_of(status_name):
    """The node of a diagnostic_updater status name: "raptor_clearance: Clearance" ->
    "raptor_clearance", "ns/raptor_clearance: Clearance" -> "raptor_clearance"; None for
    a name that is no node's ("Clearance")."""
    head, colon, _ = str(status_name).partition(": ")
    if not colon or not head:
        return None
    return head.rstrip("/").rsplit("/", 1)[-1] or None


def part_of(node):
    return TF_PART if node == TF else PARTS.get(node, Part(node.upper() + " SILENT", ""))


def silence_text(node, seconds=None, reason=None):
    """"CLEARANCE NOT CHECKED: raptor_clearance silent for 3.2 s"; with a reason instead
    of a time: "... raptor_clearance stopped: <reason>"."""
    title = part_of(node).title
    if reason == STARTING:
        return "%s: %s not heard yet (starting, %s)" % (title, node, causes.format_age(seconds))
    if reason is not None and seconds is None:
        return "%s: %s stopped: %s" % (title, node, reason)
    if node == TF:
        return "%s: tf %s behind the joint states (%s)" % (
            title, causes.format_age(seconds), reason or "its publisher hangs")
    return "%s: %s silent for %s" % (title, node, causes.format_age(seconds))


class Liveness(object):
    """The parts heard on /diagnostics and when. expected: node names that must report
    (those the launch started), counted silent from the first look if never heard;
    a part heard once is watched from then on. Times: this process's monotonic clock
    (the watcher's receipt), never the statuses' stamps, which are the sender's."""

    def __init__(self, settings, expected=(), wall=time.monotonic, others=True):
        """others: False to watch the expected parts only (not those heard)."""
        self.settings = settings
        self.others = others
        self.wall = wall
        self.started_at = wall()
        self.heard_at = collections.OrderedDict((node, None) for node in expected)
        self.stopped = {}           # node -> its reason, while it says it stopped
        self.two_sources = {}       # node -> its "Sources" message, while at ERROR
        self.tf_lag = None          # s, the newest measure (TfLag.lag)

    def on_status(self, name, level=severity.OK, message="", now=None):
        """One DiagnosticStatus's name, level and message, as received. Returns the
        seconds since this watcher started when it is the part's first report, else
        None."""
        node = node_of(name)
        if node is None:
            return None
        if node not in self.heard_at and (not self.others or node not in PARTS
                                          or len(self.heard_at) >= MAX_PARTS):
            return None
        first = self.heard_at.get(node) is None
        self.heard_at[node] = self.wall() if now is None else now
        first_after = self.heard_at[node] - self.started_at if first else None
        if name.endswith(": " + SOURCES_TASK):
            if level >= severity.ERROR:
                self.two_sources[node] = str(message)[:300]
            else:
                self.two_sources.pop(node, None)
        if name.endswith(": " + STOPPED_TASK):
            if level >= severity.ERROR:
                self.stopped[node] = str(message)[:200]
            else:
                self.stopped.pop(node, None)
        return first_after

    def silences(self, now=None):
        """The parts that have stopped, in PARTS' order (tf after them)."""
        now = self.wall() if now is None else now
        result = []
        order = list(PARTS) + [n for n in self.heard_at if n not in PARTS]
        for node in order:
            if node not in self.heard_at:
                continue
            heard = self.heard_at[node]
            silent_for = now - (self.started_at if heard is None else heard)
            if heard is None and silent_for <= self.settings.start_grace_s:
                if silent_for > self.settings.silent_after_s:
                    result.append(Silence(node, silent_for, STARTING, severity.WARN,
                                          silence_text(node, silent_for, STARTING)))
            elif silent_for > self.settings.silent_after_s:
                result.append(Silence(node, silent_for, "silent", severity.ERROR,
                                      silence_text(node, silent_for)))
            elif node in self.stopped:
                result.append(Silence(node, math.nan, self.stopped[node], severity.ERROR,
                                      silence_text(node, reason=self.stopped[node])))
            elif node in self.two_sources:
                text = self.two_sources[node]
                if text.lower().startswith("two sources"):
                    text = text[len("two sources"):]
                result.append(Silence(node, math.nan, "two sources", severity.ERROR,
                                      (TWO_SOURCES + text).strip(), TWO_SOURCES))
        if self.tf_lag is not None and self.tf_lag > self.settings.tf_lag_s:
            result.append(Silence(TF, self.tf_lag, "tf behind", severity.ERROR,
                                  silence_text(TF, self.tf_lag)))
        return result

    def silent(self, node, now=None):
        """Whether that part is among the silences now."""
        return any(s.node == node for s in self.silences(now))

    def watched(self):
        return list(self.heard_at)


def summary(silences, watched):
    """(level, message) for the watcher's own /diagnostics status."""
    if not silences:
        return severity.OK, "%d parts reporting: %s" % (len(watched), ", ".join(watched))
    return max(s.level for s in silences), "; ".join(described(s) for s in silences)


def described(silence):
    """The silence's text with what the operator loses, for logs and /diagnostics."""
    loss = "" if silence.title else part_of(silence.node).loss
    return "%s (%s)" % (silence.text, loss) if loss else silence.text


class TfLag(object):
    """How far tf is behind the joint states, from their stamps (s): both are the arm's
    sender's clock, so their difference needs no clock of ours. Lag counts only while
    joint states come: no joint state at all is the link's fault, said by its health."""

    def __init__(self):
        self.first_joint_stamp = None
        self.joint_stamp = None
        self.tf_stamp = None

    def on_joint_state(self, stamp):
        if not (math.isfinite(stamp) and stamp > 0):
            return
        if self.joint_stamp is not None and stamp < self.joint_stamp - 60.0:
            self.__init__()    # the clock went back (a bag played again): count anew
        if self.joint_stamp is None:
            self.first_joint_stamp = self.joint_stamp = stamp
        self.joint_stamp = max(self.joint_stamp, stamp)

    def on_tf(self, stamp):
        if math.isfinite(stamp) and stamp > 0:
            self.tf_stamp = stamp if self.tf_stamp is None else max(self.tf_stamp, stamp)

    def lag(self):
        """s by which tf's newest pose is older than the newest joint state (no pose on
        tf at all: since the first joint state); None before any joint state."""
        if self.joint_stamp is None:
            return None
        if self.tf_stamp is None or self.tf_stamp > self.joint_stamp + 60.0:
            return self.joint_stamp - self.first_joint_stamp
        return max(0.0, self.joint_stamp - self.tf_stamp)


def text_anchors(urdf, positions, health_text_top, count):
    """(x, y, z) in the root frame for `count` texts, one line each, above everything
    else the 3D view writes: over the arm's base, the first one line above the highest
    health text (health_text_top, m; None: none drawn), or where the first health text
    would stand (health_markers.label_anchors' rule) when there is none. No text, no
    kinematics: raptor_watch asks at each check, 10 times a second, nearly always with
    nothing to place (3 % of a core, issue 21)."""
    if count == 0:
        return []
    origins = health_markers.arm_origins(urdf, positions)
    top = max(z for _, _, z in origins.values()) + health_markers.LABEL_LIFT_M
    if health_text_top is not None:
        top = max(top, health_text_top + health_markers.LINE_SPACING_M)
    step = health_markers.ANCHOR_STEP_M
    return [(0.0, 0.0, round((top + health_markers.LINE_SPACING_M * i) / step) * step)
            for i in range(count)]

"""What the 3D view shows of the health report (raptor_viz/ArmHealth): which links to
draw in a warning colour, and the short text that says why. No ROS.

A flagged joint colours the link it moves (the joint's child) - the part whose drawn
pose cannot be trusted. A joint that is not measured (its newest value unusable: NaN,
infinite, sensor fault) marks every link it moves, its child and all below, in the
not-measured style (UNMEASURED: the ERROR colour, see-through, so that it reads as "not
there" rather than "out of limits"), with a text naming the joint, the cause and for how
long: those links are drawn where its last valid reading put them (raptor_state_publisher
holds it), while the rest of the arm stays live. A link that is not ok (stale, lost, no
data yet) colours the whole arm: the pose on screen is old or not yet known. An
operator who sees a plausible
but wrong arm is worse off than one who sees a warning. Colours and their meaning come
from the severity table (raptor_viz.link.severity), as on /diagnostics and the console.

The watchdog (HealthWatchdog, watched_highlights): the reports themselves must keep
coming. A raptor_serial_node that died or hung sends nothing, and its last (latched)
report says "ok": after HEALTH_TIMEOUT_S without one, the whole arm is drawn as a stale
link is, saying for how long nothing came.
"""
import collections
import math

from raptor_viz.link import causes, health, severity
from raptor_viz.model import joints

RED = severity.rgba(severity.ERROR)
AMBER = severity.rgba(severity.WARN)
#: Links drawn at a not-measured joint's last valid value: the level of the flag (ERROR)
#: but see-through, distinct from the solid colour of a value that is measured and wrong.
UNMEASURED = severity.rgba(severity.of_flags(health.FLAG_NOT_MEASURED), alpha=0.4)

#: raptor_serial_node publishes raptor/health at least 10 times a second (status_rate)
#: and on every change: none for this long (s) means it is dead or hung.
HEALTH_TIMEOUT_S = 1.0
#: Who is silent, for the operator.
HEALTH_SOURCE = causes.SERIAL_NODE

Highlight = collections.namedtuple("Highlight", "link color text level")
Highlight.__new__.__defaults__ = (severity.ERROR,)
Highlight.__doc__ = """A link drawn again in `color`; `text` (may be empty) says why; `level`:
the severity it stands for (the text's colour)."""


def joint_child_links(urdf):
    """joint name -> the link it moves (raptor_viz.model.urdf_model.UrdfModel)."""
    return {name: joint.child for name, joint in urdf.joints.items()}


def moving_links(urdf):
    """Every link that has a visual mesh, for the whole-arm stale overlay."""
    return [name for name, element in urdf.link_elements.items()
            if element.find("visual/geometry/mesh") is not None]


def _value_text(joint, value):
    if not math.isfinite(value):
        return "no value"
    return joint.format(value, ascii_only=True)


def highlights(report, urdf, registry=None):
    """Highlights for a report with fields link_state, last_frame_age, name, position,
    flags (the ArmHealth message or an equivalent). Empty when all is well.
    registry: the joints (model.joints), for units; default the package's."""
    registry = joints.load() if registry is None else registry
    children = joint_child_links(urdf)
    result = []
    link_level = severity.of_link(report.link_state)
    if link_level != severity.OK:
        state = health.LINK_NAMES.get(report.link_state, "link %s" % report.link_state).upper()
        text = state if not math.isfinite(report.last_frame_age) else (
            "%s: pose is %.1f s old" % (state, report.last_frame_age))
        return whole_arm(urdf, link_level, text)
    ages = getattr(report, "measured_age", ()) or ()
    drawn = set(moving_links(urdf))
    claimed = set()
    # Not measured first: every link below such a joint is drawn in that style, even if
    # a joint further out is flagged too (its own value is as good as nothing there).
    for index, (name, flags) in enumerate(zip(report.name, report.flags)):
        if not causes.not_measured(flags) or name not in urdf.joints:
            continue
        age = ages[index] if index < len(ages) else math.nan
        text = causes.not_measured_text(name, flags, age)
        for link in urdf.links_moved_by(name):
            if link in claimed or link not in drawn:
                continue
            result.append(Highlight(link, UNMEASURED, text,
                                    severity.of_flags(health.FLAG_NOT_MEASURED)))
            claimed.add(link)
            text = ""
    for name, value, flags in zip(report.name, report.position, report.flags):
        if not flags or name not in children or name not in registry:
            continue
        if causes.not_measured(flags) or children[name] in claimed:
            continue
        level = severity.of_flags(flags)
        result.append(Highlight(children[name], severity.rgba(level), "%s %s: %s" % (
            name, _value_text(registry[name], value), health.describe_flags(flags)), level))
    return result


def whole_arm(urdf, level, text):
    """Every link in the level's colour, the text on the first one."""
    return [Highlight(link, severity.rgba(level), text if i == 0 else "", level)
            for i, link in enumerate(moving_links(urdf))]


# -- the watchdog: a silent raptor_serial_node is not a healthy one --------------------

def silent_level():
    """Silence is shown as a stale link is (severity table: ERROR today): the pose on
    screen is old, or not known at all."""
    return severity.of_link(health.LINK_STALE)


def silence_text(seconds, source=HEALTH_SOURCE):
    return "NO HEALTH REPORT for %s: %s silent" % (causes.format_age(seconds), source)


def silence(arrival, now, started_at, timeout=HEALTH_TIMEOUT_S):
    """Seconds without a health report when that is more than timeout, else None.
    arrival: when the last report arrived (None: none yet, counted from started_at);
    now: the same clock (s)."""
    age = now - (started_at if arrival is None else arrival)
    return age if age > timeout else None


def first_arrival(arrival, stamp, timeout=HEALTH_TIMEOUT_S):
    """When the first report a receiver gets counts as having arrived: on arrival, unless
    its stamp was older than timeout then (the latched report of a node that has since
    died or hung, delivered when the receiver connects): from its stamp, already silent."""
    return stamp if stamp and arrival - stamp > timeout else arrival


class HealthWatchdog(object):
    """The last health report, when it arrived, and whether that is too long ago.

    Times are the receiver's clock (rospy time of receipt), not the report's stamp, which
    is the sender's clock; only the first report may count from its stamp (first_arrival).
    Before any report, silence counts from the first call of silent_for (the start).
    """

    def __init__(self, timeout=HEALTH_TIMEOUT_S):
        self.timeout = timeout
        self.report = None
        self.arrival = None        # when self.report counts as having arrived
        self.started_at = None

    def on_report(self, report, arrival, stamp=None):
        """report: the ArmHealth (or an equivalent); arrival: receiver time (s); stamp: its
        header stamp (s; 0 or None: none). Returns the arrival it is counted from."""
        if self.report is None:
            arrival = first_arrival(arrival, stamp, self.timeout)
        self.report, self.arrival = report, arrival
        return arrival

    def silent_for(self, now):
        """Seconds without a health report, if more than the timeout; None otherwise."""
        if self.started_at is None or (self.arrival is None and now < self.started_at):
            self.started_at = now
        if self.arrival is not None and now < self.arrival:
            self.arrival = now     # the clock went back (a bag played again): count anew
        return silence(self.arrival, now, self.started_at, self.timeout)


def watched_highlights(report, silent_for, urdf, registry=None):
    """What the 3D view shows with the watchdog: silent_for (s, HealthWatchdog.silent_for)
    not None: the whole arm in silent_level()'s colour, saying how long; else
    highlights(report) (nothing before the first report)."""
    if silent_for is not None:
        return whole_arm(urdf, silent_level(), silence_text(silent_for))
    return [] if report is None else highlights(report, urdf, registry)


def part_highlights(silences, urdf):
    """A text only (no link drawn: color None), over the root, for each silent part
    (display.liveness.Silence): the parts this node watches itself (raptor_watch)."""
    return [Highlight(urdf.root, None, silence.text, silence.level) for silence in silences]


# -- where the texts go: above the arm, never behind it --------------------------------

#: A text's lowest line sits this far (m) above the arm's highest link origin, and each
#: further text one LINE_SPACING_M higher: above the arm, nothing of it lies between an
#: eye looking down on it (the stored views look down 20 deg) and the text.
LABEL_LIFT_M = 0.30
LINE_SPACING_M = 0.11
#: The text's height (m): about 20 px at the default view on a 1280x800 screen.
TEXT_HEIGHT_M = 0.085
#: Anchors are rounded to this (m), so that a moving arm does not republish the
#: markers every report: they move in steps a little smaller than a line.
ANCHOR_STEP_M = 0.05


def arm_origins(urdf, positions):
    """link -> (x, y, z) of its origin in the root frame for the joint values given
    (name -> value; a joint without one at 0)."""
    values = {name: value for name, value in positions.items() if math.isfinite(value)}
    return {link: tuple(float(v) for v in urdf.link_poses(link, values)[0][:3, 3])
            for link in urdf.links}


def label_anchors(urdf, positions, highlights_):
    """(x, y, z) in the root frame for each highlight with a text, in order: over the
    flagged link's origin, above the whole arm, one line per text. Without a text, no
    kinematics: raptor_health_markers asks some 30 times a second (each report and each
    watchdog look), nearly always with nothing to anchor."""
    if not any(h.text for h in highlights_):
        return []
    origins = arm_origins(urdf, positions)
    top = max(z for _, _, z in origins.values()) + LABEL_LIFT_M
    anchors = []
    for highlight in (h for h in highlights_ if h.text):
        x, y, _ = origins[highlight.link]
        z = top + LINE_SPACING_M * len(anchors)
        anchors.append(tuple(round(v / ANCHOR_STEP_M) * ANCHOR_STEP_M for v in (x, y, z)))
    return anchors

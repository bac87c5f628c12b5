#!/usr/bin/env python3
"""rostest node: no input kills a node or a thread of the display (issue 20, item 2).

test/fuzz_topics.test starts the display's nodes; this node relays raptor_serial_node's
joint states and commands (fuzz/source/raptor -> raptor, fuzz/source/raptor/command ->
raptor/command), so that its fuzz comes from the one source the nodes follow. Then:

  1. It asks the master which topics the nodes subscribe and publish, and fails for one
     that FUZZED or OUTPUTS (NOT_CHECKED) does not name: a subscription added later is
     fuzzed, or this test says it is not.
  2. A baseline: every node answers (probe(), below) before anything is fuzzed.
  3. For each topic in FUZZED, for ~seconds_per_topic: random messages of its type and
     mutations of a valid one (fuzz_messages.py: nan, +-inf, 1e308, -0.0, denormals,
     100,000-element arrays, mismatched lengths, empty and unicode strings, wrong frames,
     zero and far-future stamps), from random.Random(seed, topic), interleaved with the
     relayed valid messages; then probe(): every node is registered with the same pid,
     answers `rosnode ping`, and does its job again within ANSWER_S:
       - tf base_link -> tool0 and -> command/tool0 newer than the probe (the state
         publishers, from raptor and raptor/command);
       - raptor/clearance newer than the probe;
       - a click on /clicked_point at the measured tool0 is answered on raptor/preview,
         the preview arm goes there on tf (preview/tool0), the preview joint state is
         repeated, the interactive marker server keeps its clients alive;
       - a stale health report (the last real one, link STALE) is drawn as such on
         raptor/health_markers;
       - raptor/tool_trace grows (a marker with a stamp newer than the probe);
       - every node that reports on /diagnostics reports again;
       - raptor/acknowledge answers.
  4. Throughout, every message the nodes publish (OUTPUTS) is walked: no non-finite
     float but the documented ones (sentinel(): "+inf when no pair is checked" ...),
     and on /tf and /tf_static no transform tf cannot take (display/stamps.py: stamped
     from 2038 on or far ahead, not finite). The nodes' tf goes into a buffer of this
     node's, for the probes; the fuzz's does not.
  5. No node logged a traceback on /rosout: rospy's "bad callback" (a subscriber's
     callback raised), or a thread that died (a rospy.Timer's callback or a worker
     raised: rostest/fuzz_site/sitecustomize.py says so on /rosout).
The counts of messages per topic, the nodes' memory and every failure are written to
$ROS_HOME/test_results/raptor_viz/fuzz_topics.txt (and printed). Params:
~seconds_per_topic, ~seed, ~nodes (the node names to watch, space-separated).
"""
import collections
import copy
import faulthandler
import json
import math
import os
import random
import re
import sys
import threading
import time
import unittest
import zlib
from xmlrpc.client import ServerProxy

import rosgraph
import rosnode
import rospkg
import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point, PointStamped, Pose, Quaternion
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import JointState, Range
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import (InteractiveMarkerFeedback, InteractiveMarkerInit,
                                    InteractiveMarkerUpdate, Marker, MarkerArray)

import fuzz_messages
from raptor_viz.display import stamps
from raptor_viz.link import health
from raptor_viz.model import joints, urdf_model
from raptor_viz.msg import ArmHealth, Clearance, Preview

NAME = "fuzz_topics"
STARTUP_S = 120.0     # every node up and answering, on 2 loaded cores
ANSWER_S = 25.0       # after a topic's fuzz, each node does its job again within this
SETTLE_S = 1.0        # from a topic's last fuzz message to the probe: queues drained
RECLICK_S = 5.0       # the probe's click again, while unanswered (see probe())
CONNECT_S = 10.0      # a fuzz publisher's subscribers connected
PACE_S = 0.01         # s between two fuzz messages
HUGE_PAUSE_S = 0.2    # and after a huge one, for the receivers to read it
HUGE_ELEMENTS = 5000
RANDOM_SHARE = 0.35   # the rest are mutations of a valid message
SOURCE = "fuzz/source/"
BASE, TIP = "base_link", "tool0"
#: The topics the nodes subscribe, in the order fuzzed. raptor/preview/joint_states
#: first: raptor_preview_state_publisher follows the first source it hears
#: (display/one_source.py), and raptor_preview publishes it once a click is solved. /tf
#: last: what it leaves in the nodes' tf buffers is checked by every probe after it.
FUZZED = [
    ("raptor/preview/joint_states", JointState),
    ("raptor", JointState),
    ("raptor/command", JointState),
    ("raptor/health", ArmHealth),
    ("altimeter", Range),
    ("/clicked_point", PointStamped),
    ("raptor_preview/feedback", InteractiveMarkerFeedback),
    ("raptor/health_markers", MarkerArray),
    ("/diagnostics", DiagnosticArray),
    ("/tf_static", TFMessage),
    ("/tf", TFMessage),
]
#: What the nodes publish, walked for non-finite floats.
OUTPUTS = {
    "/tf": TFMessage, "/tf_static": TFMessage, "/diagnostics": DiagnosticArray,
    "raptor/clearance": Clearance, "raptor/clearance_markers": MarkerArray,
    "raptor/health_markers": MarkerArray, "raptor/preview": Preview,
    "raptor/preview/joint_states": JointState, "raptor/preview/markers": MarkerArray,
    "raptor/workspace_envelope": Marker, "raptor/tool_trace": Marker,
    "raptor/watch_markers": MarkerArray,
    "raptor_preview/update": InteractiveMarkerUpdate,
    "raptor_preview/update_full": InteractiveMarkerInit,
    SOURCE + "raptor": JointState, SOURCE + "raptor/command": JointState,
    SOURCE + "raptor/latest": JointState,
}
#: Published and not walked, and why.
NOT_CHECKED = {
    "/rosout": "the nodes' log",
    "raptor/health": "raptor_serial_node's, which reads no topic; its NaNs are "
                     "documented (msg/ArmHealth.msg)",
}
#: The tf publisher of each fuzzed joint state topic: it must follow the fuzz (its
#: "Sources" status), or the fuzz was left out as a second source, unread.
FOLLOWER = {"raptor": "/raptor_state_publisher",
            "raptor/command": "/raptor_command_state_publisher",
            "raptor/preview/joint_states": "/raptor_preview_state_publisher"}
#: Read only, for templates and probes.
OBSERVED = {"raptor/health": ArmHealth}


def sentinel(message, path, value):
    """A non-finite value a message documents (msg/*.msg)."""
    if isinstance(message, Clearance):
        if path == "min_distance" and value == math.inf and not message.link_a:
            return True       # "+inf when no pair is checked"
        if path in ("seabed_depth", "seabed_age") and math.isnan(value) \
                and not message.seabed_checked:
            return True       # "NaN when not checked", "NaN when none"
    if isinstance(message, Preview):
        if path == "clearance_distance" and value == math.inf \
                and not message.clearance_checked:
            return True       # "+inf when not checked"
    return False


def resolve(topic):
    return rospy.resolve_name(topic)


def now_stamp():
    return rospy.Time.now()


class Recorder(object):
    """Everything the nodes publish: arrivals, the last message, non-finite values; the
    nodes' tf in a buffer of its own (the fuzz's tf is not in it); their log."""

    def __init__(self, me, nodes):
        self.me = me
        self.nodes = set(nodes)
        self.lock = threading.Lock()
        self.phase = "startup"
        self.arrivals = collections.defaultdict(lambda: collections.deque(maxlen=50))
        self.last = {}
        self.recent = collections.defaultdict(lambda: collections.deque(maxlen=30))
        self.counts = collections.Counter()
        self.violations = []
        self.violation_counts = collections.Counter()
        self.tracebacks = []
        self.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(60.0), debug=False)

    def subscribe(self, topic, cls, checked=True):
        rospy.Subscriber(topic, cls, lambda m: self.on_message(resolve(topic), m, checked),
                         queue_size=200)

    def on_message(self, topic, message, checked):
        caller = message._connection_header.get("callerid", "?")
        if caller == self.me:
            return
        arrival = rospy.get_time()
        bad = []
        if checked:
            bad = [(p, v) for p, v in fuzz_messages.finite_violations(message)
                   if not sentinel(message, p, v)]
        taken = []
        if topic in ("/tf", "/tf_static"):
            # what tf cannot take would end this node too (display/stamps.py)
            for index, transform in enumerate(message.transforms):
                t, r = transform.transform.translation, transform.transform.rotation
                reason = stamps.transform_refusal(transform.header.stamp.to_sec(), arrival,
                                                  (t.x, t.y, t.z), (r.x, r.y, r.z, r.w))
                if reason is None:
                    taken.append(transform)
                else:
                    bad.append(("transforms[%d]%s" % (index, ".transform" if "finite" in reason
                                                      else ".header.stamp"), reason))
        with self.lock:
            key = (topic, caller)
            self.arrivals[key].append(arrival)
            self.last[key] = (arrival, message)
            self.recent[key].append((arrival, message))
            self.counts[key] += 1
            for path, value in bad:
                self.violation_counts[(self.phase, topic, caller,
                                       re.sub(r"\[\d+\]", "[]", path))] += 1
                if len(self.violations) < 200:
                    self.violations.append((self.phase, topic, caller, path, repr(value)))
        if taken:
            for transform in taken:
                try:
                    if topic == "/tf":
                        self.buffer.set_transform(transform, caller)
                    else:
                        self.buffer.set_transform_static(transform, caller)
                except Exception:     # tf2 refuses it: nothing of ours to check
                    pass

    def on_log(self, message):
        node = message.name
        if node == self.me or node not in self.nodes:
            return
        if message.level >= Log.ERROR and ("Traceback" in message.msg
                                           or "bad callback" in message.msg):
            with self.lock:
                self.tracebacks.append((self.phase, node, "rosout", summary_of(message.msg)))

    def since(self, topic, caller, t):
        with self.lock:
            return [a for a in self.arrivals.get((resolve(topic), caller), ()) if a > t]

    def messages_since(self, topic, caller, t):
        with self.lock:
            return [m for a, m in self.recent.get((resolve(topic), caller), ()) if a > t]

    def latest(self, topic, caller):
        with self.lock:
            return self.last.get((resolve(topic), caller), (None, None))

    def callers(self, topic):
        with self.lock:
            return sorted({c for (t, c) in self.last if t == resolve(topic)})


def summary_of(text):
    """The exception line of a traceback (its last line that names an error)."""
    lines = [line for line in text.splitlines() if line.strip()]
    for line in reversed(lines):
        if re.match(r"^[A-Za-z_][\w.]*(Error|Exception|Exit|Interrupt|Warning)\b", line):
            return line.strip()[:300]
    return (lines[-1] if lines else text).strip()[:300]


class Relay(object):
    """raptor_serial_node's topic (remapped to fuzz/source/...) relayed to the display's."""

    def __init__(self, topic):
        self.publisher = rospy.Publisher(topic, JointState, queue_size=200, tcp_nodelay=True)
        self.lock = threading.Lock()
        self.last = None
        rospy.Subscriber(SOURCE + topic, JointState, self.on_message, queue_size=200,
                         tcp_nodelay=True)

    def on_message(self, message):
        with self.lock:
            self.last = message
        self.publisher.publish(message)

    def template(self):
        with self.lock:
            last = self.last
        message = copy.deepcopy(last) if last is not None else JointState()
        message.header.stamp = now_stamp()
        return message


def huge(message):
    """More than HUGE_ELEMENTS elements in its arrays (two levels down)."""
    total = 0
    stack = [(message, 0)]
    while stack:
        value, depth = stack.pop()
        for slot in getattr(value, "__slots__", ()):
            field = getattr(value, slot)
            if isinstance(field, (list, tuple, bytes)):
                total += len(field)
                if depth < 2:
                    stack.extend((e, depth + 1) for e in field[:50]
                                 if hasattr(e, "__slots__"))
            elif hasattr(field, "__slots__") and depth < 2:
                stack.append((field, depth + 1))
    return total > HUGE_ELEMENTS


class FuzzTopics(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        faulthandler.enable(sys.__stderr__)   # a crash of this node (in tf2 ...): its stack
        rospy.init_node(NAME)
        cls.me = rospy.get_name()
        cls.seconds = float(rospy.get_param("~seconds_per_topic", 4.0))
        cls.seed = int(rospy.get_param("~seed", 20))
        cls.nodes = ["/" + n for n in str(rospy.get_param("~nodes")).split()]
        cls.master = rosgraph.Master(cls.me)
        cls.registry = joints.load()
        cls.urdf = urdf_model.UrdfModel(rospy.get_param("robot_description"))
        cls.words = cls.vocabulary()
        cls.recorder = recorder = Recorder(cls.me, cls.nodes)
        for topic, kind in OUTPUTS.items():
            recorder.subscribe(topic, kind)
        for topic, kind in OBSERVED.items():
            recorder.subscribe(topic, kind, checked=False)
        rospy.Subscriber("/rosout", Log, recorder.on_log, queue_size=1000)
        cls.relays = {"raptor": Relay("raptor"), "raptor/command": Relay("raptor/command")}
        cls.publishers = {}
        for topic, kind in FUZZED:
            latch = topic == "/tf_static"
            cls.publishers[topic] = rospy.Publisher(topic, kind, queue_size=100,
                                                    latch=latch)
        cls.acknowledge = rospy.ServiceProxy("raptor/acknowledge", Trigger)
        cls.results = collections.OrderedDict()    # topic -> fuzz_and_probe()
        cls.graph_problems = []
        cls.started = time.monotonic()
        cls.baseline = cls.start_up()
        if cls.baseline is None:
            return
        cls.graph_problems = cls.check_graph()
        cls.memory_before = cls.memory()
        for topic, kind in FUZZED:
            cls.results[topic] = cls.fuzz_and_probe(topic, kind)
        cls.elapsed = time.monotonic() - cls.started
        cls.write_summary()

    # -- set-up -----------------------------------------------------------------------

    @classmethod
    def vocabulary(cls):
        links = list(cls.urdf.links)
        words = list(cls.registry.names) + links
        words += ["preview/" + link for link in links] + ["command/" + link for link in links]
        words += ["preview_target", "altimeter", BASE, TIP]
        words += [n.lstrip("/") for n in cls.nodes]
        return sorted(set(words))

    @classmethod
    def pid(cls, node):
        """The node's pid, asked of the node itself; None if it is not registered or
        does not answer."""
        try:
            uri = rosnode.get_api_uri(cls.master, node, skip_cache=True)
            if not uri:
                return None
            code, _, pid = ServerProxy(uri).getPid(cls.me)
            return pid if code == 1 else None
        except Exception:
            return None

    @classmethod
    def start_up(cls):
        """Waits for every node and a first full answer; the pids, or None."""
        deadline = time.monotonic() + STARTUP_S
        failures = {"startup": "not started"}
        while time.monotonic() < deadline and not rospy.is_shutdown():
            pids = {n: cls.pid(n) for n in cls.nodes}
            if all(pids.values()) and cls.relays["raptor"].last is not None:
                cls.pids = pids
                recorder_phase(cls.recorder, "baseline")
                failures = cls.probe(min(ANSWER_S, deadline - time.monotonic()))
                if not failures:
                    cls.reporters = sorted(
                        c for c in cls.recorder.callers("/diagnostics") if c in cls.nodes)
                    return pids
            time.sleep(1.0)
        cls.startup_failures = failures
        return None

    @staticmethod
    def rss_mb(pid):
        """The process's resident memory (MB), or None."""
        try:
            with open("/proc/%d/status" % pid) as stream:
                for line in stream:
                    if line.startswith("VmRSS:"):
                        return int(line.split()[1]) / 1024.0
        except OSError:
            return None

    @classmethod
    def memory(cls):
        return {n: cls.rss_mb(p) for n, p in cls.pids.items()}

    @classmethod
    def check_graph(cls):
        """Topics the nodes subscribe that are not fuzzed, and publish that are not
        walked."""
        publishers, subscribers, _ = cls.master.getSystemState()
        fuzzed = {resolve(t) for t, _ in FUZZED}
        walked = {resolve(t) for t in OUTPUTS} | {resolve(t) for t in NOT_CHECKED}
        problems = []
        for topic, nodes in subscribers:
            ours = sorted(set(nodes) & set(cls.nodes))
            if ours and topic not in fuzzed:
                problems.append("%s, subscribed by %s, is not fuzzed" % (topic, ", ".join(ours)))
        for topic, nodes in publishers:
            ours = sorted(set(nodes) & set(cls.nodes))
            if ours and topic not in walked:
                problems.append("%s, published by %s, is not checked" % (topic, ", ".join(ours)))
        cls.subscribers = {t: sorted(set(n) & set(cls.nodes)) for t, n in subscribers}
        return problems

    # -- the fuzz ---------------------------------------------------------------------

    @classmethod
    def template(cls, topic, kind):
        """A valid message for topic, stamped now."""
        if topic in cls.relays:
            return cls.relays[topic].template()
        stamp = now_stamp()
        tool0 = cls.tool0()
        if topic == "raptor/preview/joint_states":
            arm = [n for n in cls.registry.names if n in cls.urdf.joints]
            message = JointState(name=arm, position=[0.0] * len(arm))
        elif topic == "altimeter":
            message = Range(radiation_type=Range.ULTRASOUND, field_of_view=0.1,
                            min_range=0.1, max_range=100.0, range=5.0)
            message.header.frame_id = "altimeter"
        elif topic == "/clicked_point":
            message = PointStamped(point=Point(*tool0))
            message.header.frame_id = BASE
        elif topic == "raptor_preview/feedback":
            message = InteractiveMarkerFeedback(
                client_id="/rviz/InteractiveMarkers", marker_name="preview_target",
                control_name="move_x", event_type=InteractiveMarkerFeedback.POSE_UPDATE,
                pose=Pose(position=Point(*tool0), orientation=Quaternion(0, 0, 0, 1)))
            message.header.frame_id = BASE
        else:
            source = {"raptor/health": "/raptor_serial_node",
                      "raptor/health_markers": "/raptor_health_markers",
                      "/diagnostics": "/raptor_clearance",
                      "/tf": "/raptor_state_publisher",
                      "/tf_static": "/raptor_state_publisher"}[topic]
            _, last = cls.recorder.latest(topic, source)
            message = copy.deepcopy(last) if last is not None else kind()
        if hasattr(message, "header"):
            message.header.stamp = stamp
        for transform in getattr(message, "transforms", ()):
            transform.header.stamp = stamp
        return message

    @classmethod
    def wait_for_subscribers(cls, topic):
        expected = len(cls.subscribers.get(resolve(topic), ()))
        if resolve(topic) in {resolve(t) for t in OUTPUTS} | set(OBSERVED):
            expected += 1     # the recorder's own subscription
        publisher = cls.publishers[topic]
        deadline = time.monotonic() + CONNECT_S
        while publisher.get_num_connections() < expected and time.monotonic() < deadline:
            time.sleep(0.1)
        return publisher.get_num_connections(), expected

    @classmethod
    def fuzz_and_probe(cls, topic, kind):
        if topic == "raptor/preview/joint_states":
            cls.withdraw_preview()
        connected, expected = cls.wait_for_subscribers(topic)
        recorder_phase(cls.recorder, topic)
        rng = random.Random(cls.seed * 1000003 + zlib.crc32(topic.encode()))
        counts = collections.Counter()
        publisher = cls.publishers[topic]
        started = time.monotonic()
        while time.monotonic() - started < cls.seconds and not rospy.is_shutdown():
            if rng.random() < RANDOM_SHARE:
                message, made = fuzz_messages.random_message(kind, rng, cls.words), "random"
            else:
                message, _ = fuzz_messages.mutate(cls.template(topic, kind), rng, cls.words)
                made = "mutated"
            try:
                publisher.publish(message)
            except rospy.ROSSerializationException:
                counts["unsendable"] += 1
                continue
            counts[made] += 1
            big = huge(message)
            counts["huge"] += big
            time.sleep(PACE_S + (HUGE_PAUSE_S if big else 0.0))
        fuzzed_s = time.monotonic() - started
        recorder_phase(cls.recorder, "after " + topic)
        followed = cls.followed(topic, time.monotonic() - started)
        time.sleep(SETTLE_S)
        probe_started = time.monotonic()
        failures = cls.probe(ANSWER_S)
        if followed is not None and followed != cls.me:
            failures["fuzz read"] = "%s followed %s, not the fuzz: it was left out unread" % (
                FOLLOWER[topic], followed)
        if connected < expected:
            failures["connections"] = "%d of %d subscribers connected when fuzzed" % (
                connected, expected)
        with cls.recorder.lock:
            for phase, node, where, line in cls.recorder.tracebacks:
                if phase in (topic, "after " + topic):
                    failures["traceback in %s (%s)" % (node, where)] = line
        return {"counts": dict(counts), "failures": failures, "fuzzed_s": fuzzed_s,
                "answered_s": time.monotonic() - probe_started, "memory": cls.memory()}

    @classmethod
    def followed(cls, topic, seconds):
        """The source the topic's tf publisher said it followed during the last
        seconds (its "Sources" status), or None for a topic without one."""
        if topic not in FOLLOWER:
            return None
        since = rospy.get_time() - seconds
        for report in reversed(cls.recorder.messages_since("/diagnostics", FOLLOWER[topic],
                                                           since)):
            for status in report.status:
                if status.name.endswith(": Sources"):
                    values = {v.key: v.value for v in status.values}
                    return values.get("Followed", "?")
        return "no Sources status"

    @classmethod
    def withdraw_preview(cls):
        """A refused click (NaN): raptor_preview withdraws its preview and stops
        repeating its joint state, so that the fuzz is the one source
        raptor_preview_state_publisher follows after one_source's window."""
        message = PointStamped(point=Point(math.nan, 0.0, 0.0))
        message.header.frame_id = BASE
        message.header.stamp = now_stamp()
        cls.publishers["/clicked_point"].publish(message)
        time.sleep(1.5)

    # -- the probe --------------------------------------------------------------------

    @classmethod
    def tool0(cls):
        """The measured tool0 in base_link (the nodes' tf), or a reachable point."""
        try:
            t = cls.recorder.buffer.lookup_transform(BASE, TIP, rospy.Time(0)).transform
            point = (t.translation.x, t.translation.y, t.translation.z)
            if all(math.isfinite(v) for v in point):
                return point
        except Exception:
            pass
        return (0.8, 0.0, 0.3)

    @classmethod
    def tf_stamp(cls, target, source):
        try:
            return cls.recorder.buffer.lookup_transform(target, source, rospy.Time(0))
        except Exception:
            return None

    @classmethod
    def probe(cls, timeout):
        """{check: why it failed} after each node was asked to do its job once more."""
        failures = {}
        for node in cls.nodes:
            pid = cls.pid(node)
            if pid is None:
                failures[node] = "not registered or not answering"
            elif pid != cls.pids[node]:
                failures[node] = "pid %s, was %s: restarted" % (pid, cls.pids[node])
            elif not os.path.exists("/proc/%d" % pid):
                failures[node] = "pid %d gone" % pid
            elif not rosnode.rosnode_ping(node, max_count=1):
                failures[node] = "no answer to rosnode ping"
        t0 = rospy.get_time()
        rec = cls.recorder
        point = cls.tool0()
        click = PointStamped(point=Point(*point))
        click.header.frame_id = BASE
        click.header.stamp = now_stamp()
        cls.publishers["/clicked_point"].publish(click)
        _, report = rec.latest("raptor/health", "/raptor_serial_node")
        if report is not None:
            stale = copy.deepcopy(report)
            stale.link_state = health.LINK_STALE
            stale.header.stamp = now_stamp()
            cls.publishers["raptor/health"].publish(stale)

        def fresh_tf(frame):
            def check():
                found = cls.tf_stamp(BASE, frame)
                if found is None:
                    return "no tf %s -> %s" % (BASE, frame)
                if found.header.stamp.to_sec() <= t0:
                    return "tf %s -> %s not updated (%.1f s old)" % (
                        BASE, frame, rospy.get_time() - found.header.stamp.to_sec())
            return check

        def arrived(topic, node):
            def check():
                if not rec.since(topic, node, t0):
                    return "nothing on %s from %s" % (topic, node)
            return check

        def preview_answer():
            arrival, answer = rec.latest("raptor/preview", "/raptor_preview")
            if answer is None or arrival <= t0:
                _, report = rec.latest("/diagnostics", "/raptor_preview")
                said = [s.message for s in getattr(report, "status", ())
                        if s.name.endswith(": Preview")]
                return "no raptor/preview answer to the click (its status: %s)" % said
            p = answer.target.position
            if max(abs(a - b) for a, b in zip((p.x, p.y, p.z), point)) > 1e-6:
                return "raptor/preview answered another target (%s)" % answer.text

        def preview_arm():
            arrival, answer = rec.latest("raptor/preview", "/raptor_preview")
            if answer is None or arrival <= t0:
                return "no answer yet"
            if not answer.has_solution:
                return "the click at the measured tool0 has no solution: %s" % answer.text
            found = cls.tf_stamp(BASE, "preview/" + TIP)
            if found is None or found.header.stamp.to_sec() < arrival - 1.0:
                return "preview/%s not on tf" % TIP
            t = found.transform.translation
            if max(abs(a - b) for a, b in zip((t.x, t.y, t.z), point)) > 2e-3:
                return "preview/%s at %s, not at the click %s" % (TIP, (t.x, t.y, t.z), point)
            if not rec.since("raptor/preview/joint_states", "/raptor_preview", arrival):
                return "the preview joint state is not repeated"

        def stale_drawn():
            if report is None:
                return "no raptor/health report from raptor_serial_node to send again"
            drawn = rec.messages_since("raptor/health_markers", "/raptor_health_markers", t0)
            if not any("STALE" in m.text for array in drawn for m in array.markers):
                return "a STALE report is not drawn on raptor/health_markers (%d arrays)" % (
                    len(drawn))

        def trace_grows():
            arrival, marker = rec.latest("raptor/tool_trace", "/raptor_tracer")
            if marker is None or marker.header.stamp.to_sec() <= t0:
                return "raptor/tool_trace does not grow"

        checks = collections.OrderedDict([
            ("tf %s" % TIP, fresh_tf(TIP)),
            ("tf command/%s" % TIP, fresh_tf("command/" + TIP)),
            ("raptor/clearance", arrived("raptor/clearance", "/raptor_clearance")),
            ("raptor/preview", preview_answer),
            ("preview arm", preview_arm),
            ("raptor_preview/update", arrived("raptor_preview/update", "/raptor_preview")),
            ("raptor/health_markers", stale_drawn),
            ("raptor/tool_trace", trace_grows),
        ])
        for node in getattr(cls, "reporters", []):
            checks["/diagnostics from %s" % node] = arrived("/diagnostics", node)
        deadline = time.monotonic() + timeout
        pending = dict(checks)
        why = {}
        clicked = time.monotonic()
        while pending and time.monotonic() < deadline and not rospy.is_shutdown():
            if "raptor/preview" in pending and time.monotonic() - clicked > RECLICK_S:
                # A fuzzed drag refused after the click withdraws the click's answer
                # (raptor_preview: the newest input wins, and topics are not ordered
                # between them); one solve may take seconds (a target blocked by a limit)
                click.header.stamp = now_stamp()
                cls.publishers["/clicked_point"].publish(click)
                clicked = time.monotonic()
            for name, check in list(pending.items()):
                reason = check()
                if reason is None:
                    del pending[name]
                else:
                    why[name] = reason
            time.sleep(0.1)
        for name in pending:
            failures[name] = why.get(name, "not checked")
        try:
            rospy.wait_for_service("raptor/acknowledge", timeout=5.0)
            answer = cls.acknowledge()
            if not answer.success:
                failures["raptor/acknowledge"] = "answered no: %s" % answer.message
        except Exception as error:
            failures["raptor/acknowledge"] = "no answer: %s" % error
        return failures

    # -- the report -------------------------------------------------------------------

    @classmethod
    def write_summary(cls):
        lines = ["fuzz_topics: seed %d, %.1f s per topic, %.0f s in all"
                 % (cls.seed, cls.seconds, cls.elapsed)]
        for topic, result in cls.results.items():
            counts = result["counts"]
            lines.append("%-28s %5d random %5d mutated (%d huge, %d unsendable) in %.1f s; "
                         "answered in %.1f s; %s" % (
                             topic, counts.get("random", 0), counts.get("mutated", 0),
                             counts.get("huge", 0), counts.get("unsendable", 0),
                             result["fuzzed_s"], result["answered_s"],
                             "ok" if not result["failures"] else
                             "FAILED: " + json.dumps(result["failures"], sort_keys=True)))
        previous = cls.memory_before
        for topic, result in cls.results.items():
            grown = ["%s +%.0f" % (n.lstrip("/"), result["memory"][n] - previous[n])
                     for n in cls.nodes if result["memory"].get(n) and previous.get(n)
                     and result["memory"][n] - previous[n] >= 5.0]
            if grown:
                lines.append("memory grown (MB) with %s: %s" % (topic, ", ".join(grown)))
            previous = result["memory"]
        with cls.recorder.lock:
            violations = dict(cls.recorder.violation_counts)
        for (phase, topic, caller, path), n in sorted(violations.items()):
            lines.append("non-finite: %d x %s %s from %s, during %s" % (n, topic, path,
                                                                       caller, phase))
        for problem in cls.graph_problems:
            lines.append("graph: " + problem)
        with cls.recorder.lock:
            counts = dict(cls.recorder.counts)
        walked = collections.Counter()
        for (topic, caller), n in counts.items():
            if topic in {resolve(t) for t in OUTPUTS}:
                walked[topic] += n
        last = list(cls.results.values())[-1]["memory"] if cls.results else {}
        lines.append("resident memory (MB), before the fuzz -> after: " + ", ".join(
            "%s %.0f -> %.0f" % (n.lstrip("/"), cls.memory_before[n] or 0, last.get(n) or 0)
            for n in cls.nodes))
        lines.append("walked for non-finite values: " + ", ".join(
            "%s %d" % item for item in sorted(walked.items())))
        text = "\n".join(lines)
        print(text)
        rospy.loginfo(text)
        directory = os.path.join(rospkg.get_test_results_dir(), "raptor_viz")
        os.makedirs(directory, exist_ok=True)
        with open(os.path.join(directory, "fuzz_topics.txt"), "w") as stream:
            stream.write(text + "\n")

    # -- the checks -------------------------------------------------------------------

    def setUp(self):
        self.assertIsNotNone(self.baseline, "the nodes never all answered before the fuzz "
                             "(within %.0f s): %s" % (STARTUP_S, getattr(
                                 self, "startup_failures", None)))

    def test_every_subscribed_topic_is_fuzzed_and_every_output_checked(self):
        self.assertEqual([], self.graph_problems)
        for topic, result in self.results.items():
            self.assertGreater(result["counts"].get("random", 0), 0, topic)
            self.assertGreater(result["counts"].get("mutated", 0), 0, topic)

    def test_every_node_is_alive_and_answering_after_each_topic(self):
        failed = {topic: result["failures"] for topic, result in self.results.items()
                  if result["failures"]}
        self.assertEqual({}, failed, json.dumps(failed, indent=1, sort_keys=True))

    def test_no_node_logged_a_traceback(self):
        with self.recorder.lock:
            tracebacks = list(self.recorder.tracebacks)
        self.assertEqual([], tracebacks[:10], "%d tracebacks on /rosout" % len(tracebacks))

    def test_nothing_published_is_non_finite(self):
        with self.recorder.lock:
            violations = list(self.recorder.violations)
        self.assertEqual([], violations[:20], "%d non-finite values, e.g. %s" % (
            len(violations), violations[:5]))


def recorder_phase(recorder, phase):
    with recorder.lock:
        recorder.phase = phase


if __name__ == "__main__":
    rostest.rosrun("raptor_viz", NAME, FuzzTopics, sys.argv)

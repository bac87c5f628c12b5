"""raptor_watch: every part of the display watched from outside it.

Every raptor_viz node reports on /diagnostics every report_period_s (nodes.reporting);
this node, in a process of its own, names each one that falls silent for silent_after_s
(display.liveness): dead or hung, its last words prove nothing. It also names tf when
the newest pose on it is older than the newest joint state by more than tf_lag_s (a hung
tf publisher, or robot_state_publisher, which sends no diagnostics).

Publishes
- raptor/watch_markers (visualization_msgs/MarkerArray): one text per silent part, in
  the ERROR text colour, above the arm and above the health texts ("CLEARANCE NOT
  CHECKED: raptor_clearance silent for 3.2 s"); refreshed, with a lifetime
  (nodes.refreshed_markers), so that they go if this node goes.
- /diagnostics "Parts": OK with the parts heard, or ERROR naming each silent part and
  what the operator loses.
The dead part's own markers go by themselves (their lifetime); raptor_health_markers
watches this node in turn, and the console watches every part itself.

Subscribes /diagnostics, raptor (the joint states: their newest stamp, and the pose, for
the texts' place), /tf (the newest stamp of a link the arm's joints move) and
raptor/health_markers (where the highest health text stands).

Params: ~expected: the node names the launch started, space-separated (each is silent
from the start until heard; a raptor_viz node heard once is watched anyway).
"""
import math
import threading

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from sensor_msgs.msg import JointState
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from raptor_viz.display import health_markers, liveness
from raptor_viz.link import severity
from raptor_viz.model import urdf_model
from raptor_viz.nodes import newest_tf, refreshed_markers, reporting
from raptor_viz.nodes.master_watch import watch_master

NAME = "raptor_watch"


class Watch(object):
    """urdf: model.urdf_model.UrdfModel; publisher: takes a MarkerArray; log: (level,
    text) for the transitions. The callbacks come from rospy's threads, check() from a
    timer."""

    def __init__(self, settings, urdf, publisher, expected=(), log=None, stamp=None,
                 on_change=None):
        """stamp: () -> the markers' header stamp (when this node said it); on_change:
        called when the silences change (the "Parts" status is sent at once then)."""
        self.stamp = stamp
        self.on_change = on_change
        self.liveness = liveness.Liveness(settings, [n for n in expected if n != NAME])
        self.tf_lag = liveness.TfLag()
        self.urdf = urdf
        self.arm_links = {j.child for j in urdf.joints.values() if j.type != "fixed"}
        self.publisher = publisher
        self.log = log or (lambda level, text: None)
        self.positions = {}
        self.health_text_top = None
        self.shown = None
        self.named = set()
        self.lock = threading.Lock()

    def on_diagnostics(self, message):
        with self.lock:
            for status in message.status:
                if liveness.node_of(status.name) != NAME:
                    first = self.liveness.on_status(status.name, status.level, status.message)
                    if first is not None:
                        self.log(severity.OK, "%s first heard %.1f s after this watcher "
                                 "started" % (liveness.node_of(status.name), first))

    def on_joint_state(self, message):
        with self.lock:
            self.tf_lag.on_joint_state(message.header.stamp.to_sec())
            if len(message.name) == len(message.position) and len(message.name) <= 100:
                self.positions.update((n, float(v)) for n, v in zip(message.name, message.position)
                                      if n in self.urdf.joints and math.isfinite(v))

    def on_tf(self, message):
        newest = max((t.header.stamp.to_sec() for t in message.transforms
                      if t.child_frame_id in self.arm_links), default=None)
        if newest is not None:
            with self.lock:
                self.tf_lag.on_tf(newest)

    def on_health_markers(self, message):
        tops = [m.pose.position.z for m in message.markers
                if m.type == Marker.TEXT_VIEW_FACING and m.action == Marker.ADD
                and math.isfinite(m.pose.position.z)]
        with self.lock:
            self.health_text_top = max(tops) if tops else None

    def check(self, now=None):
        """One look: publishes the texts when they changed; returns the silences."""
        with self.lock:
            self.liveness.tf_lag = self.tf_lag.lag()
            silences = self.liveness.silences(now)
            anchors = liveness.text_anchors(self.urdf, self.positions, self.health_text_top,
                                            len(silences))
        if self.log_changes(silences) and self.on_change is not None:
            self.on_change()
        key = [(s.text, a) for s, a in zip(silences, anchors)]
        if key != self.shown:
            self.shown = key
            self.publisher.publish(MarkerArray(markers=self.markers(silences, anchors)))
        return silences

    def log_changes(self, silences):
        named = {s.node: s for s in silences}
        for node in sorted(set(named) - self.named):
            self.log(severity.ERROR, liveness.described(named[node]))
        for node in sorted(self.named - set(named)):
            self.log(severity.OK, "%s reports again" % node)
        changed = set(named) != self.named
        self.named = set(named)
        return changed

    def markers(self, silences, anchors):
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id = self.urdf.root     # framed: see nodes/health_markers.py
        result = [clear]
        stamp = self.stamp() if self.stamp is not None else None
        for index, (silence, anchor) in enumerate(zip(silences, anchors)):
            text = Marker(type=Marker.TEXT_VIEW_FACING, ns="raptor_watch", id=index,
                          text=silence.text,
                          color=ColorRGBA(*severity.text_rgba(silence.level)),
                          pose=Pose(position=Point(*anchor), orientation=Quaternion(0, 0, 0, 1)),
                          scale=Vector3(0, 0, health_markers.TEXT_HEIGHT_M))
            text.header.frame_id = self.urdf.root
            if stamp is not None:
                text.header.stamp = stamp
            result.append(text)
        return result

    def diagnose(self, stat):
        """The "Parts" status."""
        with self.lock:
            silences = self.liveness.silences()
            watched = self.liveness.watched()
            lag = self.liveness.tf_lag
        level, message = liveness.summary(silences, watched)
        stat.summary(level, message)
        for node in watched:
            stat.add(node, "silent" if any(s.node == node for s in silences) else "reporting")
        stat.add("tf behind the joint states (s)", "unknown" if lag is None else "%.3f" % lag)
        return stat


def main():
    settings = liveness.load()
    rospy.init_node(NAME)
    watch_master(keep=("robot_description",))
    log = {severity.OK: rospy.loginfo, severity.ERROR: rospy.logerr}
    node = Watch(settings, urdf_model.UrdfModel(rospy.get_param("robot_description")),
                 refreshed_markers.RefreshedMarkers(rospy.Publisher(
                     "raptor/watch_markers", MarkerArray, queue_size=2, latch=True),
                     settings).start(),
                 expected=str(rospy.get_param("~expected", "")).split(),
                 log=lambda level, text: log[level]("%s: %s" % (NAME, text)),
                 stamp=rospy.Time.now, on_change=lambda: updater.force_update())
    rospy.Subscriber("/diagnostics", DiagnosticArray, node.on_diagnostics, queue_size=100)
    # raw, the newest of each publisher decoded at each check: not 100 (raptor/latest)
    # or 500 (/tf, raptor on other sources) decodes a second
    joint_states = newest_tf.NewestTf("raptor", message_class=JointState)
    tf = newest_tf.NewestTf()
    rospy.Subscriber("raptor/health_markers", MarkerArray, node.on_health_markers,
                     queue_size=1)
    updater = reporting.start("raptor", [("Parts", node.diagnose)], settings)

    def check(_):
        for _caller, message in joint_states.take():
            node.on_joint_state(message)
        for _caller, message in tf.take():
            node.on_tf(message)
        node.check()
    rospy.Timer(rospy.Duration(1.0 / settings.check_rate_hz), check)
    rospy.spin()


if __name__ == "__main__":
    main()

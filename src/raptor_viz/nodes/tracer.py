"""raptor_tracer: the path of tool0 over the last seconds (thesis chapter 6's tracer).

Publishes raptor/tool_trace (visualization_msgs/Marker, LINE_LIST in ~frame: the trace's
stretches, display.tracer.Trace.segments). Lines from tf, rather than rviz's own trail,
work on rviz 1.14 too. Params: ~window (s,
10), ~rate (Hz, 30), ~frame (base_link), ~tip (tool0), ~require_health (false).

The trace draws where the arm went, so it grows only while the health report vouches for
the poses: it stops growing (and stays drawn) while raptor/health says the link is not
ok, or while no report has arrived for HEALTH_TIMEOUT_S (1 s; the same watchdog as the
3D view's, display.health_markers.HealthWatchdog). When it grows again, a new stretch
begins: no line joins the poses before and after the gap. It stops too while a joint that
moves the tip is not measured (its tf is held at the last valid value: the tip drawn
there is not where the arm is), and says so once on the log; the 3D view's warning names
the joint. A source without raptor_serial_node
(sim, gui) sends no reports: there it grows from the first, unless ~require_health (set
by display.launch for the live sources), which makes it wait for one.
"""
import sys
import threading

import rospy
import tf2_ros
from geometry_msgs.msg import Point, Quaternion, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker

from raptor_viz.display import health_markers, tracer
from raptor_viz.link import causes, health, severity
from raptor_viz.model import urdf_model
from raptor_viz.msg import ArmHealth
from raptor_viz.nodes import (newest_tf, parameters, refreshed_markers, reporting, running,
                              tf_buffer)
from raptor_viz.nodes.master_watch import watch_master

LINE_WIDTH = 0.006                            # m
COLOR = ColorRGBA(0.2, 0.85, 1.0, 0.9)        # cyan: not a warning colour


class ToolTracer(object):
    """Extends the trace with each new pose of tip in frame and publishes it.
    publisher: takes a Marker. require_health: no growth before a first health report.
    on_health(report, arrival) for each raptor/health report; on_transform(transform,
    now) for each look-up of tf."""

    def __init__(self, frame, tip, window_s, publisher, require_health=False,
                 timeout=health_markers.HEALTH_TIMEOUT_S, tip_joints=None):
        self.frame, self.tip = frame, tip
        self.trace = tracer.Trace(window_s)
        self.publisher = publisher
        self.last_stamp = None
        self.require_health = require_health
        self.watchdog = health_markers.HealthWatchdog(timeout)
        # the joints that move the tip (None: every joint in the report)
        self.tip_joints = None if tip_joints is None else set(tip_joints)
        self.unmeasured = []
        self.points_drawn = 0
        self._points = {}      # (x, y, z) -> its Point, for the points the trace has
        # on_health comes from the subscriber's thread, on_transform from the main loop.
        self.lock = threading.Lock()

    def on_health(self, report, arrival):
        """report: ArmHealth; arrival: rospy time (s) it was received."""
        stamp = report.header.stamp
        with self.lock:
            self.watchdog.on_report(report, arrival,
                                    None if stamp.is_zero() else stamp.to_sec())

    def vouched(self, now):
        """May a new pose extend the trace at now (s)? Not while the last report says the
        link is not ok or is too old; without any, only if no report is required."""
        with self.lock:
            report = self.watchdog.report
            if report is None and not self.require_health:
                return True
            if not (self.watchdog.silent_for(now) is None and report is not None
                    and report.link_state == health.LINK_OK):
                return False
            unmeasured = [name for name, flags in zip(report.name, report.flags)
                          if causes.not_measured(flags)
                          and (self.tip_joints is None or name in self.tip_joints)]
            if unmeasured != self.unmeasured:
                self.unmeasured = unmeasured
                if unmeasured:
                    rospy.logwarn("raptor_tracer: %s: the trace stops" % causes.no_answer(
                        "tool trace", unmeasured=unmeasured))
            return not unmeasured

    def points(self):
        """The trace's segments as geometry_msgs/Point, two per segment. A point stays
        in the trace for the whole window (300 ticks at 30 Hz): its message is made once
        and kept while the trace has it, rather than 600 made on every tick (about a
        third of this node's time, issue 21)."""
        kept, made = self._points, {}
        result = []
        for pair in self.trace.segments():
            for p in pair:
                point = made.get(p) or kept.get(p) or Point(*p)
                made[p] = point
                result.append(point)
        self._points = made
        return result

    def diagnose(self, stat):
        """The "Trace" status: this node's heartbeat, and whether the trace grows."""
        with self.lock:
            unmeasured = list(self.unmeasured)
        if unmeasured:
            stat.summary(severity.OK, causes.no_answer("tool trace", unmeasured=unmeasured))
        else:
            stat.summary(severity.OK, "tracing %s in %s" % (self.tip, self.frame))
        stat.add("Points drawn", str(self.points_drawn))
        return stat

    def on_transform(self, transform, now):
        """transform: the TransformStamped of tip in frame, or None if there is none; now:
        rospy time (s). Only new tf extends the trace: a stale arm's trace stops, it is
        not re-stamped. Returns the Marker published, or None."""
        if transform is None or transform.header.stamp == self.last_stamp:
            return None
        if not self.vouched(now):
            self.trace.interrupt()
            return None
        self.last_stamp = transform.header.stamp
        t = transform.transform.translation
        self.trace.add(self.last_stamp.to_sec(), (t.x, t.y, t.z))
        marker = Marker(type=Marker.LINE_LIST, ns="raptor_trace", id=0, color=COLOR,
                        scale=Vector3(LINE_WIDTH, 0, 0), points=self.points())
        self.points_drawn = len(marker.points)
        marker.pose.orientation = Quaternion(0, 0, 0, 1)
        marker.header.frame_id = self.frame
        marker.header.stamp = self.last_stamp
        self.publisher.publish(marker)
        return marker


def tip_joints(urdf, tip):
    """The names of the joints between the root and tip of urdf (a UrdfModel); None
    without one (then every joint of the report counts)."""
    if urdf is None:
        return None
    return [joint.name for joint in urdf.chain(tip)]


def main():
    rospy.init_node("raptor_tracer")
    watch_master()
    try:
        window_s = parameters.positive_number("~window", 10.0)
        rate_hz = parameters.positive_number("~rate", 30.0)
    except parameters.BadParameter as error:
        sys.stderr.write("raptor_tracer: %s\n" % error)
        return reporting.stay_down(str(error))
    description = rospy.get_param("robot_description", "")
    urdf = urdf_model.UrdfModel(description) if description else None
    node = ToolTracer(rospy.get_param("~frame", "base_link"), rospy.get_param("~tip", "tool0"),
                      window_s,
                      refreshed_markers.RefreshedMarkers(
                          rospy.Publisher("raptor/tool_trace", Marker, queue_size=2)).start(),
                      bool(rospy.get_param("~require_health", False)),
                      tip_joints=tip_joints(urdf, rospy.get_param("~tip", "tool0")))
    rospy.Subscriber("raptor/health", ArmHealth,
                     lambda report: node.on_health(report, rospy.get_time()), queue_size=10)
    reporting.start("raptor", [("Trace", node.diagnose)])
    # not tf2_ros.Buffer: tf can end a node; not TransformListener: it decodes all of /tf
    listener = newest_tf.NewestTfListener(tf_buffer.CheckedBuffer(urdf=urdf))

    def trace():
        try:
            transform = listener.lookup(node.frame, node.tip)
        except tf2_ros.TransformException:
            transform = None
        node.on_transform(transform, rospy.get_time())
        return True
    running.rate_loop(rate_hz, trace)
    return 0


if __name__ == "__main__":
    sys.exit(main())

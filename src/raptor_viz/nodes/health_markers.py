"""raptor_health_markers: the health report (raptor/health) drawn into the 3D view.

Publishes raptor/health_markers (visualization_msgs/MarkerArray): each link whose pose
cannot be trusted is drawn again in its severity's colour (raptor_viz.link.severity: red
for ERROR, amber for WARN), with a short text saying why. The markers are frame-locked
to the links, so they move with the arm. The texts are not: each sits above the whole
arm (display.health_markers.label_anchors, from the report's joint values), one line per
fault, in the light shade of its severity, so the arm never hides them.

A watchdog (display.health_markers.HealthWatchdog) checks WATCHDOG_RATE_HZ times a second
that reports keep arriving: after HEALTH_TIMEOUT_S (1 s) without one - raptor_serial_node
died or hung, and its latched last report still says ok - the whole arm is drawn in the
colour of a stale link with "NO HEALTH REPORT for ... s", until reports come again. Time
is this node's rospy time of receipt (the bag's clock in a replay), not the stamps.

The markers live liveness.yaml's marker_lifetime_s and are sent again every
report_period_s (nodes.refreshed_markers): a dead or hung raptor_health_markers takes
its warnings off the screen, and raptor_watch names it. This node in turn watches
raptor_watch: while the watcher is silent on /diagnostics, one more text says so
("PARTS NOT WATCHED: raptor_watch silent for ..."), since no other node would.

HealthMarkers takes its publisher as an argument and the times as call arguments, so that
pytest drives it without a master; main() makes the ROS connections.
"""
import math
import threading

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from raptor_viz.display import health_markers, liveness
from raptor_viz.link import severity
from raptor_viz.model import joints, transforms, urdf_model
from raptor_viz.msg import ArmHealth
from raptor_viz.nodes import refreshed_markers, reporting
from raptor_viz.nodes.master_watch import watch_master

WATCHDOG_RATE_HZ = 20.0   # checks/s: silence is shown at most 50 ms after the timeout


class HealthMarkers(object):
    """urdf: model.urdf_model.UrdfModel of robot_description; publisher: takes a
    MarkerArray (raptor/health_markers, latched). on_health(report, arrival) for each
    report, check(now) from a timer; both publish only what changed."""

    def __init__(self, urdf, publisher, timeout=health_markers.HEALTH_TIMEOUT_S,
                 watcher=None, on_change=None):
        """watcher: a display.liveness.Liveness of raptor_watch, or None (not watched);
        on_change: called (without the lock) when the watched parts named silent change,
        so that the "Markers" status says it at once, not at its next period."""
        self.urdf = urdf
        self.watcher = watcher
        self.on_change = on_change
        self.naming = ()          # the watcher's silent parts show() drew last
        self.named = ()           # ... and check() last said on /diagnostics
        self.publisher = publisher
        self.shown = None
        self.watchdog = health_markers.HealthWatchdog(timeout)
        self.silent = False
        self.positions = {}       # joint -> last finite value reported: the texts' anchors
        # rospy calls on_health from the subscriber's thread, check from the timer's.
        self.lock = threading.Lock()

    def on_health(self, report, arrival):
        """report: ArmHealth; arrival: rospy time (s) it was received."""
        with self.lock:
            stamp = report.header.stamp
            # Only the model's joints: a report with thousands of unknown names (a
            # wrong or fuzzed publisher) would otherwise grow this without bound, and
            # every text's anchors would cost time in proportion (issue 21).
            self.positions.update((n, v) for n, v in zip(report.name, report.position)
                                  if n in self.urdf.joints and math.isfinite(v))
            self.watchdog.on_report(report, arrival,
                                    None if stamp.is_zero() else stamp.to_sec())
            self.show(arrival)

    def check(self, now):
        """The watchdog's look (s, rospy time): draws the silence, if there is one."""
        with self.lock:
            self.show(now)
            changed, self.named = self.naming != self.named, self.naming
        if changed and self.on_change is not None:
            self.on_change()

    def show(self, now):
        silent_for = self.watchdog.silent_for(now)
        if (silent_for is not None) != self.silent:
            self.silent = silent_for is not None
            if self.silent:
                rospy.logwarn("no raptor/health for %.1f s: the arm is drawn stale",
                              silent_for)
            else:
                rospy.loginfo("raptor/health again: the arm is drawn as reported")
        highlights = health_markers.watched_highlights(self.watchdog.report, silent_for,
                                                       self.urdf)
        if self.watcher is not None:
            silences = self.watcher.silences()
            self.naming = tuple(s.node for s in silences)
            highlights = highlights + health_markers.part_highlights(silences, self.urdf)
        anchors = health_markers.label_anchors(self.urdf, self.positions, highlights)
        if (highlights, anchors) == self.shown:
            return
        self.shown = highlights, anchors
        # In base_link, not frameless: rviz applies a frameless DELETEALL at once but
        # queues framed markers to its next frame, so an array that follows within one
        # frame would clear nothing and old warnings would stay drawn (docs/clearance.md).
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id = "base_link"
        markers = [clear]
        texts = iter(anchors)
        for index, highlight in enumerate(highlights):
            markers += self.markers_for(index, highlight,
                                        next(texts) if highlight.text else None)
        self.publisher.publish(MarkerArray(markers=markers))

    def on_diagnostics(self, message):
        """DiagnosticArray: raptor_watch's reports, for its liveness."""
        if self.watcher is None:
            return
        with self.lock:
            for status in message.status:
                self.watcher.on_status(status.name, status.level, status.message)

    def diagnose(self, stat):
        """The "Markers" status: this node's heartbeat, and what it draws."""
        with self.lock:
            shown = self.shown[0] if self.shown else []
            silent = self.silent
        texts = [h.text for h in shown if h.text]
        level = max([h.level for h in shown if h.text] or [severity.OK])
        stat.summary(level, "; ".join(texts)[:300] if texts else "no warning drawn")
        stat.add("Links drawn in a warning colour", str(len(shown)))
        stat.add("Health reports silent", "yes" if silent else "no")
        return stat

    def markers_for(self, index, highlight, anchor):
        color = ColorRGBA(*(highlight.color or (0, 0, 0, 0)))
        result = []
        visual = (None if highlight.color is None
                  else self.urdf.visual(highlight.link))
        if visual is not None:
            mesh = Marker(type=Marker.MESH_RESOURCE, ns="raptor_health", id=2 * index,
                          mesh_resource=visual.filename, frame_locked=True, color=color,
                          pose=Pose(position=Point(*visual.xyz), orientation=Quaternion(
                              *transforms.quaternion_from_rpy(visual.rpy))),
                          scale=Vector3(*visual.scale))
            mesh.header.frame_id = highlight.link
            result.append(mesh)
        if highlight.text:
            text = Marker(type=Marker.TEXT_VIEW_FACING, ns="raptor_health_text", id=2 * index + 1,
                          text=highlight.text,
                          color=ColorRGBA(*severity.text_rgba(highlight.level)),
                          pose=Pose(position=Point(*anchor),
                                    orientation=Quaternion(0, 0, 0, 1)),
                          scale=Vector3(0, 0, health_markers.TEXT_HEIGHT_M))
            text.header.frame_id = self.urdf.root
            result.append(text)
        return result


def main():
    joints.load()   # a bad joints.yaml or joint_limits.yaml: one line, exit 2, before registering
    rospy.init_node("raptor_health_markers")
    watch_master(keep=("robot_description",))
    settings = liveness.load()
    watch_watcher = bool(rospy.get_param("~watch_watcher", False))
    node = HealthMarkers(urdf_model.UrdfModel(rospy.get_param("robot_description")),
                         refreshed_markers.RefreshedMarkers(rospy.Publisher(
                             "raptor/health_markers", MarkerArray, queue_size=2,
                             latch=True), settings).start(),
                         watcher=liveness.Liveness(settings, ["raptor_watch"], others=False)
                         if watch_watcher else None,
                         on_change=lambda: updater.force_update())
    rospy.Subscriber("raptor/health", ArmHealth,
                     lambda report: node.on_health(report, rospy.get_time()), queue_size=10)
    if watch_watcher:
        rospy.Subscriber("/diagnostics", DiagnosticArray, node.on_diagnostics, queue_size=50)
    updater = reporting.start("raptor", [("Markers", node.diagnose)], settings)
    rospy.Timer(rospy.Duration(1.0 / WATCHDOG_RATE_HZ), lambda event: node.check(rospy.get_time()))
    rospy.spin()


if __name__ == "__main__":
    main()

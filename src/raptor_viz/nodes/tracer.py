"""raptor_tracer: the path of tool0 over the last seconds (thesis chapter 6's tracer).

Publishes raptor/tool_trace (visualization_msgs/Marker, LINE_STRIP in ~frame). A line
strip from tf, rather than rviz's own trail, works on rviz 1.14 too. Params: ~window (s,
10), ~rate (Hz, 30), ~frame (base_link), ~tip (tool0).
"""
import rospy
import tf2_ros
from geometry_msgs.msg import Point, Quaternion, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker

from raptor_viz.display import tracer

LINE_WIDTH = 0.006                            # m
COLOR = ColorRGBA(0.2, 0.85, 1.0, 0.9)        # cyan: not a warning colour


class ToolTracer(object):
    """Extends the trace with each new pose of tip in frame and publishes it.
    publisher: takes a Marker."""

    def __init__(self, frame, tip, window_s, publisher):
        self.frame, self.tip = frame, tip
        self.trace = tracer.Trace(window_s)
        self.publisher = publisher
        self.last_stamp = None

    def on_transform(self, transform):
        """transform: the TransformStamped of tip in frame, or None if there is none.
        Only new tf extends the trace: a stale arm's trace stops, it is not re-stamped.
        Returns the Marker published, or None."""
        if transform is None or transform.header.stamp == self.last_stamp:
            return None
        self.last_stamp = transform.header.stamp
        t = transform.transform.translation
        self.trace.add(self.last_stamp.to_sec(), (t.x, t.y, t.z))
        marker = Marker(type=Marker.LINE_STRIP, ns="raptor_trace", id=0, color=COLOR,
                        scale=Vector3(LINE_WIDTH, 0, 0),
                        points=[Point(*p) for p in self.trace.points()])
        marker.pose.orientation = Quaternion(0, 0, 0, 1)
        marker.header.frame_id = self.frame
        marker.header.stamp = self.last_stamp
        self.publisher.publish(marker)
        return marker


def main():
    rospy.init_node("raptor_tracer")
    node = ToolTracer(rospy.get_param("~frame", "base_link"), rospy.get_param("~tip", "tool0"),
                      float(rospy.get_param("~window", 10.0)),
                      rospy.Publisher("raptor/tool_trace", Marker, queue_size=2))
    buffer = tf2_ros.Buffer()
    tf2_ros.TransformListener(buffer)
    rate = rospy.Rate(float(rospy.get_param("~rate", 30.0)))
    while not rospy.is_shutdown():
        try:
            transform = buffer.lookup_transform(node.frame, node.tip, rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ExtrapolationException,
                tf2_ros.ConnectivityException):
            transform = None
        node.on_transform(transform)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()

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


def main():
    rospy.init_node("raptor_tracer")
    frame, tip = rospy.get_param("~frame", "base_link"), rospy.get_param("~tip", "tool0")
    trace = tracer.Trace(float(rospy.get_param("~window", 10.0)))
    buffer = tf2_ros.Buffer()
    tf2_ros.TransformListener(buffer)
    publisher = rospy.Publisher("raptor/tool_trace", Marker, queue_size=2)
    last_stamp = None
    rate = rospy.Rate(float(rospy.get_param("~rate", 30.0)))
    while not rospy.is_shutdown():
        try:
            transform = buffer.lookup_transform(frame, tip, rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ExtrapolationException,
                tf2_ros.ConnectivityException):
            transform = None
        # Only new tf extends the trace: a stale arm's trace stops, it is not re-stamped.
        if transform is not None and transform.header.stamp != last_stamp:
            last_stamp = transform.header.stamp
            t = transform.transform.translation
            trace.add(last_stamp.to_sec(), (t.x, t.y, t.z))
            marker = Marker(type=Marker.LINE_STRIP, ns="raptor_trace", id=0, color=COLOR,
                            scale=Vector3(LINE_WIDTH, 0, 0),
                            points=[Point(*p) for p in trace.points()])
            marker.pose.orientation = Quaternion(0, 0, 0, 1)
            marker.header.frame_id = frame
            marker.header.stamp = last_stamp
            publisher.publish(marker)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()

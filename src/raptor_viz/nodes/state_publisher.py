"""raptor_state_publisher: robot_state_publisher's job for the live arm, frame by frame.

Subscribes joint_states (sensor_msgs/JointState) and publishes, for every message, one
tf2_msgs/TFMessage on /tf with the message's own stamp: each moving joint's transform
(raptor_viz.model.joint_transforms); the fixed joints once on /tf_static (latched).

Why not robot_state_publisher on the live path (docs/performance.md): Debian's 1.15
subscribes with a queue of one message and makes three parameter-server calls per
message (ros/robot_state_publisher#200), so at the arm's 500 frames/s it skips frames and
loads the master. Here every message read from the socket is taken (no queue trimming;
if this node falls behind, it is the publisher's own queue that overflows, and the gap
in header.seq is reported), nothing is throttled, and a message is never re-stamped: a
joint state without a stamp or with names and positions of different lengths is
refused, a repeated stamp is published once, a joint whose value is not finite gets no
transform (its links' tf ages, so rviz shows them as lost rather than at a made-up pose).

Params: robot_description (URDF, as robot_state_publisher).

StatePublisher takes the tf tree, the publishers and the clock as arguments, so that
pytest drives it without a master; main() makes the ROS connections.
"""
import threading

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from raptor_viz.model import joint_transforms, urdf_model

WARNING_PERIOD = 10.0   # s between repeats of one warning


def to_message(transform, stamp):
    message = TransformStamped()
    message.header.stamp = stamp
    message.header.frame_id, message.child_frame_id = transform.parent, transform.child
    t, r = message.transform.translation, message.transform.rotation
    t.x, t.y, t.z = transform.translation
    r.x, r.y, r.z, r.w = transform.rotation
    return message


class StatePublisher(object):
    """tree: model.joint_transforms.JointTransforms; publisher: takes TFMessage (/tf);
    static_broadcaster: takes a list of TransformStamped (/tf_static); clock: () ->
    rospy.Time, for the static transforms' stamp."""

    def __init__(self, tree, publisher, static_broadcaster, clock):
        self.tree = tree
        # rospy calls back from one thread per publisher of joint_states.
        self.lock = threading.Lock()
        self.last_stamp = None
        self.last_seq = {}
        self.skipped = 0
        self.publisher = publisher
        static_broadcaster.sendTransform([to_message(t, clock()) for t in tree.static])

    def on_joint_state(self, message):
        with self.lock:
            self.publish(message)

    def publish(self, message):
        caller = message._connection_header["callerid"]
        self.count_skipped(caller, message)
        stamp = message.header.stamp
        if stamp.is_zero():
            rospy.logerr_throttle(WARNING_PERIOD, "joint state from %s has no stamp: not "
                                  "published to tf" % caller)
            return
        if len(message.name) != len(message.position):
            rospy.logerr_throttle(WARNING_PERIOD, "joint state from %s has %d names and %d "
                                  "positions: not published to tf"
                                  % (caller, len(message.name), len(message.position)))
            return
        if stamp == self.last_stamp:
            return
        self.last_stamp = stamp
        transforms, not_finite = self.tree.moving(dict(zip(message.name, message.position)))
        if not_finite:
            rospy.logwarn_throttle(WARNING_PERIOD, "joint value not finite, no tf for: %s"
                                   % ", ".join(not_finite))
        if transforms:
            self.publisher.publish(TFMessage([to_message(t, stamp) for t in transforms]))

    def count_skipped(self, caller, message):
        """Gaps in one publisher's header.seq (rospy numbers each message it sends) are
        joint states lost before they reached us: the publisher's queue overflowed
        because this node fell behind."""
        if caller not in self.last_seq and self.last_seq:
            rospy.logwarn("joint states from %s as well as %s: their poses interleave on tf"
                          % (caller, ", ".join(sorted(self.last_seq))))
        last = self.last_seq.get(caller)
        self.last_seq[caller] = message.header.seq
        if last is not None and message.header.seq > last + 1:
            self.skipped += message.header.seq - last - 1
            rospy.logwarn_throttle(WARNING_PERIOD, "%d joint states lost before tf so far: "
                                   "this node fell behind %s" % (self.skipped, caller))


def main():
    rospy.init_node("raptor_state_publisher")
    tree = joint_transforms.JointTransforms(
        urdf_model.UrdfModel(rospy.get_param("robot_description")))
    node = StatePublisher(tree, rospy.Publisher("/tf", TFMessage, queue_size=1000),
                          tf2_ros.StaticTransformBroadcaster(), rospy.Time.now)
    rospy.Subscriber("joint_states", JointState, node.on_joint_state, queue_size=None,
                     tcp_nodelay=True)
    rospy.spin()


if __name__ == "__main__":
    main()

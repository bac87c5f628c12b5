"""nodes/newest_tf.py: /tf raw, the newest message of each publisher decoded only when
asked (raptor_tracer, raptor_preview, raptor_watch), instead of every message decoded
and stored as tf2_ros.TransformListener does (issue 21: 9.5 % of a core for the tracer
at 500 joint states a second)."""
import io

import pytest
import rospy
import tf2_ros
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from conftest import transform_stamped as transform
from raptor_viz.nodes import newest_tf, tf_buffer

NOW = 1798000000.0
pytestmark = pytest.mark.usefixtures("ros_wall_clock")


def raw(caller, *transforms):
    """What rospy hands an AnyMsg subscriber: the bytes and the connection header."""
    buff = io.BytesIO()
    TFMessage(transforms=list(transforms)).serialize(buff)
    message = rospy.AnyMsg()
    message.deserialize(buff.getvalue())
    message._connection_header = {"callerid": caller}
    return message


def test_only_each_publisher_s_newest_message_is_decoded():
    tf = newest_tf.NewestTf(subscribe=False)
    for i in range(500):
        tf.on_raw(raw("/raptor_state_publisher", transform(NOW + i * 0.002, 0.001 * i)))
    tf.on_raw(raw("/raptor_command_state_publisher", transform(NOW, 5.0, "command/tool0")))
    taken = dict(tf.take())
    assert set(taken) == {"/raptor_state_publisher", "/raptor_command_state_publisher"}
    newest = taken["/raptor_state_publisher"].transforms[0]
    assert newest.transform.translation.x == pytest.approx(0.499)
    assert newest.header.stamp.to_sec() == pytest.approx(NOW + 0.998)
    assert tf.take() == []                                   # nothing new since


def test_joint_states_are_taken_newest_first_decoded_as_joint_states():
    states = newest_tf.NewestTf("raptor", subscribe=False, message_class=JointState)
    for i in range(100):
        buff = io.BytesIO()
        JointState(name=["elbow_pivot"], position=[0.01 * i]).serialize(buff)
        message = rospy.AnyMsg()
        message.deserialize(buff.getvalue())
        message._connection_header = {"callerid": "/raptor_serial_node"}
        states.on_raw(message)
    ((caller, newest),) = states.take()
    assert caller == "/raptor_serial_node" and isinstance(newest, JointState)
    assert newest.position == pytest.approx((0.99,))


def test_an_undecodable_message_is_counted_and_dropped_and_the_rest_taken():
    tf = newest_tf.NewestTf(subscribe=False)
    bad = rospy.AnyMsg()
    bad.deserialize(b"\xff\xff\xff\x7f garbage")               # claims 2^31 transforms
    bad._connection_header = {"callerid": "/fuzz"}
    tf.on_raw(bad)
    tf.on_raw(raw("/raptor_state_publisher", transform(NOW, 0.3)))
    assert [caller for caller, _ in tf.take()] == ["/raptor_state_publisher"]
    assert tf.undecodable == 1


def test_a_flood_of_publishers_keeps_a_bounded_store():
    tf = newest_tf.NewestTf(subscribe=False)
    for i in range(newest_tf.MAX_PUBLISHERS * 3):
        tf.on_raw(raw("/caller_%d" % i, transform(NOW, 0.1)))
    assert len(tf.newest) == newest_tf.MAX_PUBLISHERS
    assert "/caller_%d" % (newest_tf.MAX_PUBLISHERS * 3 - 1) in tf.newest


def listener():
    made = newest_tf.NewestTfListener(tf_buffer.CheckedBuffer(debug=False, clock=lambda: NOW),
                                      subscribe=False)
    made.on_static(TFMessage(transforms=[transform(NOW, 0.0, "base_link_static")]))
    return made


def test_a_lookup_sees_the_newest_pose_sent_before_it():
    tf = listener()
    for i in range(50):
        tf.tf.on_raw(raw("/raptor_state_publisher", transform(NOW + i * 0.002, 0.01 * i)))
    found = tf.lookup("base_link", "tool0")
    assert found.transform.translation.x == pytest.approx(0.49)
    assert found.header.stamp.to_sec() == pytest.approx(NOW + 0.098)
    tf.tf.on_raw(raw("/raptor_state_publisher", transform(NOW + 0.1, 0.7)))
    assert tf.lookup("base_link", "tool0").transform.translation.x == pytest.approx(0.7)


def test_a_lookup_waits_its_timeout_for_a_frame_then_raises_tf2_s_error():
    tf = listener()
    times = iter([0.0, 0.0, 0.1, 0.25])
    slept = []
    with pytest.raises(tf2_ros.TransformException):
        tf.lookup("base_link", "tool0", 0.2, clock=lambda: next(times),
                  sleep=slept.append)
    assert len(slept) == 2


def test_a_transform_arriving_while_waiting_is_found():
    tf = listener()
    tries = []

    def sleep(_):
        tries.append(1)
        tf.tf.on_raw(raw("/raptor_state_publisher", transform(NOW, 0.2)))

    found = tf.lookup("base_link", "tool0", 1.0, clock=lambda: 0.0, sleep=sleep)
    assert found.transform.translation.x == pytest.approx(0.2) and len(tries) == 1

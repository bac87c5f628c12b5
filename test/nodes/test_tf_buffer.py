"""nodes/tf_buffer.py: the tf buffer of raptor_preview and raptor_tracer refuses what
would end or hold them (test/fuzz_topics.test found it: one tf stamped 2^32 - 1 s
ended both nodes with SIGABRT, one stamped 4e9 s with SIGSEGV at the next lookup)."""
import math
import subprocess
import sys
import textwrap

import pytest
import rospy

from conftest import transform_stamped as transform
from raptor_viz.nodes import tf_buffer

NOW = 1798000000.0
pytestmark = pytest.mark.usefixtures("ros_wall_clock")


LOOKUP_AFTER = textwrap.dedent("""
    import sys, rospy, tf2_ros
    from geometry_msgs.msg import TransformStamped
    from raptor_viz.nodes import tf_buffer
    buffer = (tf2_ros.Buffer(debug=False) if sys.argv[1] == "plain"
              else tf_buffer.CheckedBuffer(debug=False, clock=lambda: %r))
    def transform(secs):
        message = TransformStamped()
        message.header.frame_id, message.child_frame_id = "base_link", "tool0"
        message.header.stamp = rospy.Time(secs)
        message.transform.rotation.w = 1.0
        return message
    rospy.rostime.set_rostime_initialized(True)
    buffer.set_transform(transform(%d), "arm")
    buffer.set_transform(transform(int(sys.argv[2])), "fuzz")
    buffer.lookup_transform("base_link", "tool0", rospy.Time(0))
    print("alive")
""" % (NOW, int(NOW)))


def run(kind, secs):
    return subprocess.run([sys.executable, "-c", LOOKUP_AFTER, kind, str(secs)],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)


@pytest.mark.parametrize("secs", [2 ** 31, 2 ** 32 - 1])
def test_a_plain_tf2_buffer_dies_of_one_stamp_from_2038_on(secs):
    """The cause: tf2 itself (Debian 12's 0.7): SIGSEGV in the Python binding's lookup
    from 2^31 s, SIGABRT in the C++ core's insert near 2^32 s."""
    result = run("plain", secs)
    assert result.returncode < 0 and b"alive" not in result.stdout, result


@pytest.mark.parametrize("secs", [2 ** 31, 2 ** 32 - 1])
def test_the_checked_buffer_lives_through_it(secs):
    result = run("checked", secs)
    assert result.returncode == 0 and b"alive" in result.stdout, result.stderr.decode()


def test_what_tf_cannot_take_is_refused_and_counted_and_the_rest_taken():
    buffer = tf_buffer.CheckedBuffer(debug=False, clock=lambda: NOW)
    assert buffer.set_transform(transform(NOW), "arm") is not False
    for bad in (transform(2.0 ** 31), transform(NOW + 3600.0), transform(NOW, x=math.inf)):
        assert buffer.set_transform(bad, "fuzz") is False
    assert buffer.set_transform_static(transform(2.0 ** 31, child="camera"), "fuzz") is False
    assert buffer.refused == 4
    found = buffer.lookup_transform("base_link", "tool0", rospy.Time(0))
    assert (found.header.stamp.to_sec(), found.transform.translation.x) == \
        pytest.approx((NOW, 0.1))
    assert buffer.set_transform(transform(NOW + 0.01, x=0.2), "arm") is not False
    assert buffer.lookup_transform("base_link", "tool0", rospy.Time(0)) \
        .transform.translation.x == pytest.approx(0.2)


def reparent(buffer, static):
    """The arm's gripper -> tool0 (static, as robot_state_publisher sends it) and
    wrist_yaw -> gripper; then one "junk -> tool0" (static or not); the lookup after."""
    def under(parent, stamp, child):
        message = transform(stamp, child=child)
        message.header.frame_id = parent
        return message
    buffer.set_transform_static(under("gripper", NOW, "tool0"), "arm")
    buffer.set_transform(under("wrist_yaw", NOW, "gripper"), "arm")
    junk = under("junk", NOW + 0.005, "tool0")
    taken = (buffer.set_transform_static if static else buffer.set_transform)(junk, "fuzz")
    buffer.set_transform(under("wrist_yaw", NOW + 0.01, "gripper"), "arm")
    return taken, buffer.lookup_transform("wrist_yaw", "tool0", rospy.Time(0))


@pytest.mark.parametrize("static", [True, False])
def test_a_plain_buffer_loses_tool0_to_one_transform_under_another_parent(static):
    """The cause (CI45's fuzz_topics: raptor_tracer's trace stopped for good)."""
    import tf2_ros
    with pytest.raises(tf2_ros.TransformException):
        reparent(tf2_ros.Buffer(debug=False), static)


@pytest.mark.parametrize("static", [True, False])
def test_the_checked_buffer_keeps_the_urdf_s_parent(static, arm_xml):
    from raptor_viz.model import urdf_model
    buffer = tf_buffer.CheckedBuffer(debug=False, clock=lambda: NOW,
                                     urdf=urdf_model.UrdfModel(arm_xml))
    taken, found = reparent(buffer, static)
    assert taken is False and buffer.refused == 1
    assert found.header.stamp.to_sec() == pytest.approx(NOW + 0.01)

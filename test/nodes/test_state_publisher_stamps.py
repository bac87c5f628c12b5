"""raptor_state_publisher puts on tf no stamp that would end or hold a tf listener
(display/stamps.py; test/fuzz_topics.test found it: one joint state stamped 2^32 - 1 s,
put on tf by raptor_preview_state_publisher, ended raptor_preview and raptor_tracer)."""
import time

import diagnostic_updater
import pytest
import rospy
from sensor_msgs.msg import JointState

from conftest import expand_xacro
from raptor_viz.model import joint_transforms, urdf_model
from raptor_viz.nodes import state_publisher

URDF = urdf_model.UrdfModel(expand_xacro())
pytestmark = pytest.mark.usefixtures("ros_wall_clock")


class Recorder(list):
    def publish(self, message):
        self.append(message)

    def sendTransform(self, transforms):
        self.append(transforms)


def joint_state(stamp, value=0.3):
    message = JointState(name=["elbow_pivot"], position=[value])
    message.header.stamp = rospy.Time.from_sec(stamp)
    message._connection_header = {"callerid": "/raptor_serial_node"}
    return message


@pytest.mark.parametrize("stamp", [2.0 ** 31, 4.0e9, 2.0 ** 32 - 1])
def test_a_joint_state_stamped_from_2038_on_is_not_put_on_tf(stamp):
    tf = Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(URDF), tf,
                                          Recorder(), rospy.Time.now)
    node.on_joint_state(joint_state(stamp))
    assert tf == [] and node.refused_stamps == 1


def test_a_joint_state_stamped_far_ahead_is_not_put_on_tf_and_the_arm_goes_on():
    tf = Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(URDF), tf,
                                          Recorder(), rospy.Time.now)
    now = time.time()
    node.on_joint_state(joint_state(now + 86400.0, 1.0))    # a day ahead: would hold tf
    node.on_joint_state(joint_state(now, 0.4))
    assert [m.transforms[0].header.stamp.to_sec() for m in tf] == pytest.approx([now])
    status = node.diagnose_sources(diagnostic_updater.DiagnosticStatusWrapper())
    assert {v.key: v.value for v in status.values}[
        "Joint states refused for their stamp"] == "1"

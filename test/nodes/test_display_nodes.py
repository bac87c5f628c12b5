"""The other nodes' logic without a master: raptor_state_publisher, raptor_health_markers,
raptor_tracer, raptor_camera and raptor_sim_publisher, each driven with recording
publishers."""
import math

import numpy as np
import pytest
import rospy
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import JointState

from conftest import expand_xacro
from raptor_viz.link import health, severity
from raptor_viz.model import joint_transforms, joints, urdf_model
from raptor_viz.nodes import camera, health_markers, sim_publisher, state_publisher, tracer
from raptor_viz.msg import ArmHealth

URDF = urdf_model.UrdfModel(expand_xacro())
REGISTRY = joints.load()


@pytest.fixture(autouse=True, scope="module")
def wall_clock_ros_time():
    """The node classes run here without rospy.init_node() and without a master. rospy's
    throttled log calls read rospy.Time.now(), which init_node would have started on the
    wall clock; this does the same, nothing more."""
    rospy.rostime.set_rostime_initialized(True)


class Recorder(list):
    def publish(self, message):
        self.append(message)

    def sendTransform(self, transforms):   # tf2_ros.StaticTransformBroadcaster's call
        self.append(transforms)


def joint_state(stamp, **values):
    message = JointState(name=list(values), position=list(values.values()))
    message.header.stamp = rospy.Time.from_sec(stamp)
    message._connection_header = {"callerid": "/raptor_serial_node"}
    return message


@pytest.fixture
def publisher():
    tf, static = Recorder(), Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(URDF), tf, static,
                                          lambda: rospy.Time.from_sec(1.0))
    return node, tf, static


def test_fixed_joints_go_once_to_tf_static(publisher):
    node, tf, static = publisher
    (sent,) = static
    assert {t.child_frame_id for t in sent} >= {"tool0"} and not tf


def test_every_joint_state_is_one_tf_message_with_its_own_stamp(publisher):
    node, tf, _ = publisher
    node.on_joint_state(joint_state(5.0, elbow_pivot=0.3))
    node.on_joint_state(joint_state(5.01, elbow_pivot=0.31))
    assert [m.transforms[0].header.stamp.to_sec() for m in tf] == pytest.approx([5.0, 5.01])
    assert tf[0].transforms[0].child_frame_id == URDF.joints["elbow_pivot"].child


def test_unstamped_repeated_or_mismatched_joint_states_give_no_tf(publisher):
    node, tf, _ = publisher
    node.on_joint_state(joint_state(0.0, elbow_pivot=0.3))               # no stamp
    bad = joint_state(6.0, elbow_pivot=0.3)
    bad.position = [0.3, 0.4]                                            # 1 name, 2 values
    node.on_joint_state(bad)
    node.on_joint_state(joint_state(7.0, elbow_pivot=0.3))
    node.on_joint_state(joint_state(7.0, elbow_pivot=0.4))               # same stamp
    assert len(tf) == 1


def test_a_joint_that_is_not_a_number_gets_no_transform(publisher):
    node, tf, _ = publisher
    node.on_joint_state(joint_state(8.0, elbow_pivot=math.nan, wrist_pitch=0.1))
    (message,) = tf
    assert [t.child_frame_id for t in message.transforms] == [URDF.joints["wrist_pitch"].child]


def health_report(link_state=health.LINK_OK, **flags):
    return ArmHealth(link_state=link_state, last_frame_age=0.01, name=list(REGISTRY.names),
                     position=[0.0] * len(REGISTRY),
                     flags=[flags.get(n, 0) for n in REGISTRY.names])


def test_health_markers_are_published_on_a_change_only():
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    node.on_health(health_report(elbow_pivot=health.FLAG_FROZEN))
    node.on_health(health_report(elbow_pivot=health.FLAG_FROZEN))
    assert len(out) == 1
    mesh, text = out[0].markers[1:]
    assert mesh.header.frame_id == "forearm" and mesh.frame_locked
    assert (mesh.color.r, mesh.color.g, mesh.color.b) == pytest.approx(severity.RGB[severity.ERROR])
    assert "frozen" in text.text
    node.on_health(health_report())
    assert len(out) == 2 and len(out[1].markers) == 1                    # DELETEALL only


def transform(stamp, x):
    message = TransformStamped()
    message.header.stamp = rospy.Time.from_sec(stamp)
    message.transform.translation.x = x
    return message


def test_the_tracer_grows_with_new_tf_only():
    out = Recorder()
    node = tracer.ToolTracer("base_link", "tool0", 10.0, out)
    assert node.on_transform(None) is None
    node.on_transform(transform(1.0, 0.5))
    node.on_transform(transform(1.0, 0.5))                               # the same tf again
    node.on_transform(transform(1.1, 0.6))
    assert len(out) == 2 and [p.x for p in out[-1].points] == [0.5, 0.6]
    assert out[-1].header.stamp.to_sec() == 1.1                          # never re-stamped


class FakeCapture(object):
    def __init__(self, frames):
        self.frames = list(frames)
        self.rewound = 0

    def read(self):
        return (True, self.frames.pop(0)) if self.frames else (False, None)

    def set(self, prop, value):
        self.rewound += 1

    def release(self):
        pass


def test_the_camera_publishes_frames_loops_a_file_and_says_once_when_missing():
    out, logs = Recorder(), []
    capture = FakeCapture([np.zeros((4, 6, 3), np.uint8)])
    node = camera.CameraNode("video.avi", "camera", out, lambda: rospy.Time.from_sec(3.0),
                             lambda level, text: logs.append(level), lambda source: capture)
    assert node.step() and out[0].width == 6 and out[0].encoding == "bgr8"
    assert not node.step() and capture.rewound == 1                      # a file loops
    missing = camera.CameraNode("/dev/video9", "camera", out, None,
                                lambda level, text: logs.append(level), lambda source: None)
    assert not missing.step() and not missing.step()
    assert logs.count("error") == 1


def test_the_sim_publisher_stamps_each_pose_with_its_time():
    out = Recorder()
    node = sim_publisher.SimPublisher(lambda t: [t] * 6, out, rospy.Time.from_sec(10.0))
    node.publish(rospy.Time.from_sec(12.5))
    assert out[0].position == [2.5] * 6 and out[0].header.stamp.to_sec() == 12.5
    assert len(out[0].name) == 6

"""raptor_serial_node's logic without a master: what it publishes for each frame, what it
never publishes, its health reports and /diagnostics content (SerialNode driven with a
scripted port, recording publishers and a clock of our own)."""
import math

import pytest
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
from diagnostic_updater import DiagnosticStatusWrapper

from raptor_viz.link import health, protocol, settings as link_settings, severity
from raptor_viz.model import data_files, joints
from raptor_viz.nodes import serial_node

REGISTRY = joints.load()
INSIDE = [0.1, -0.5, 1.0, 0.2, 0.1, 0.0, 0.05]


@pytest.fixture(autouse=True, scope="module")
def wall_clock_ros_time():
    """The node classes run here without rospy.init_node() and without a master. rospy's
    throttled log calls read rospy.Time.now(), which init_node would have started on the
    wall clock; this does the same, nothing more."""
    rospy.rostime.set_rostime_initialized(True)


class Clock(object):
    def __init__(self, t=100.0):
        self.t = t

    def __call__(self):
        return rospy.Time.from_sec(self.t)


class ScriptedPort(object):
    """A port reader whose reads return the chunks queued, then nothing."""

    def __init__(self):
        self.chunks = []
        self.is_open = True
        self.opened_count = 1
        self.closed = False

    def read(self, timeout):
        return self.chunks.pop(0) if self.chunks else b""

    def close(self):
        self.closed = True


class Recorder(list):
    def publish(self, message):
        # the node reuses one JointState object: keep what it held when published
        self.append((message.header.stamp, list(getattr(message, "position", []))))
        self.messages = getattr(self, "messages", []) + [message]


def frame(sequence, positions=INSIDE, status=(0,) * 7):
    return protocol.encode_telemetry(sequence, sequence * 10000, positions, status)


@pytest.fixture
def node():
    settings = link_settings.load({"port": "/dev/ttyTEST"})
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    clock = Clock()
    made = serial_node.SerialNode(settings, REGISTRY, thresholds, ScriptedPort(), Recorder(),
                                  Recorder(), clock)
    made.test_clock = clock
    return made


def feed(node, *chunks, dt=0.01):
    for chunk in chunks:
        node.reader.chunks.append(chunk)
        node.poll()
        node.test_clock.t += dt


def test_each_valid_frame_is_one_joint_state_stamped_when_received(node):
    feed(node, frame(0), frame(1), frame(2))
    stamps = [stamp.to_sec() for stamp, _ in node.joint_pub]
    assert stamps == pytest.approx([100.0, 100.01, 100.02])
    assert node.joint_pub.messages[0].name == list(REGISTRY.names)
    assert node.joint_pub[1][1] == pytest.approx(INSIDE, abs=1e-6)   # float32 on the wire


def test_garbage_and_a_bad_crc_are_counted_never_published(node):
    bad = bytearray(frame(1))
    bad[10] ^= 0xFF
    feed(node, frame(0), b"\x13\x37garbage\x00", bytes(bad), frame(2))
    assert len(node.joint_pub) == 2
    assert node.rejected() >= 2


def test_a_nan_frame_is_never_a_pose_and_is_flagged(node):
    feed(node, frame(0), frame(1, INSIDE[:3] + [math.nan] + INSIDE[4:]))
    assert len(node.joint_pub) == 1
    report = node.health_pub.messages[-1]
    assert report.flags[REGISTRY.index("wrist_pitch")] & health.FLAG_NOT_FINITE


def test_an_out_of_limit_value_is_published_as_measured_and_flagged(node):
    elbow = REGISTRY.index("elbow_pivot")
    beyond = list(INSIDE)
    beyond[elbow] = math.radians(130.0)
    feed(node, frame(0), frame(1, beyond))
    assert node.joint_pub[-1][1][elbow] == pytest.approx(math.radians(130.0), abs=1e-6)
    assert node.health_pub.messages[-1].flags[elbow] & health.FLAG_OUT_OF_LIMITS


def test_silence_is_reported_stale_and_nothing_is_re_stamped(node):
    feed(node, *[frame(k) for k in range(10)])
    published = len(node.joint_pub)
    node.test_clock.t += 1.0
    node.poll()
    assert len(node.joint_pub) == published                 # no pose made up
    report = node.health_pub.messages[-1]
    assert report.link_state == health.LINK_STALE
    assert report.last_frame_age == pytest.approx(1.01, abs=0.02)
    assert "no valid frame for" in report.link_message


def test_diagnostics_say_what_the_severity_table_says(node):
    feed(node, *[frame(k) for k in range(5)])
    stat = node.diagnose_link(DiagnosticStatusWrapper())
    assert stat.level == DiagnosticStatus.OK and "frames/s" in stat.message
    node.test_clock.t += 1.0
    stat = node.diagnose_link(DiagnosticStatusWrapper())
    assert stat.level == severity.of_link(health.LINK_STALE) == DiagnosticStatus.ERROR
    names = [name for name, _ in node.diagnostic_tasks()]
    assert names == ["Serial link"] + ["Joint %s" % n for n in REGISTRY.names]


def test_the_port_and_the_record_are_closed_on_shutdown(node, tmp_path):
    node.record = open(str(tmp_path / "raw"), "ab", buffering=0)
    calls = iter([False, False, True])
    node.reader.chunks += [frame(0), frame(1)]
    node.spin(lambda: next(calls))
    assert node.reader.closed and node.record.closed
    assert (tmp_path / "raw").read_bytes() == frame(0) + frame(1)


def test_a_status_rate_that_is_not_positive_is_refused():
    settings = link_settings.load()
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    with pytest.raises(ValueError, match="status_rate"):
        serial_node.SerialNode(settings, REGISTRY, thresholds, ScriptedPort(), Recorder(),
                               Recorder(), Clock(), status_rate=0)

"""raptor_serial_node's logic without a master: what it publishes for each frame, what it
never publishes, its health reports and /diagnostics content (SerialNode driven with a
scripted port, recording publishers and a clock of our own)."""
import errno
import math
import os

import pytest
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
from diagnostic_updater import DiagnosticStatusWrapper

from raptor_viz.link import health, port_writer, protocol, settings as link_settings, severity
from raptor_viz.model import data_files, joints
from raptor_viz.nodes import serial_node

REGISTRY = joints.load()
SENSORS = health.sensors_from_yaml(data_files.load_yaml("sensors.yaml"), REGISTRY)
INSIDE = [0.1, -0.5, 1.0, 0.2, 0.1, 0.0, 0.05]


pytestmark = pytest.mark.usefixtures("ros_wall_clock")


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
        self.failed_attempts = 0
        self.silent_reconnects = 0
        self.last_problem = None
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


def command(sequence, positions=INSIDE):
    """A command frame of the master arm, sampled with telemetry frame `sequence`."""
    return protocol.encode_command(sequence, sequence * 10000, positions)


def make_node(settings=None):
    settings = settings or link_settings.load({"port": "/dev/ttyTEST"})
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    clock = Clock()
    made = serial_node.SerialNode(settings, REGISTRY, thresholds, SENSORS, ScriptedPort(),
                                  Recorder(), Recorder(), clock, command_publisher=Recorder())
    made.test_clock = clock
    return made


@pytest.fixture
def node():
    return make_node()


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


def test_a_nan_value_is_left_out_and_the_other_joints_stay_live(node):
    """Per-joint validity (docs/health.md): the NaN joint is not named, never sent as
    NaN nor as its old value; the six others are published as measured."""
    feed(node, frame(0), frame(1, INSIDE[:3] + [math.nan] + INSIDE[4:]))
    assert len(node.joint_pub) == 2
    partial = node.joint_pub.messages[1]
    assert "wrist_pitch" not in partial.name and len(partial.name) == 6
    assert dict(zip(partial.name, partial.position)) == pytest.approx(
        {n: v for n, v in zip(REGISTRY.names, INSIDE) if n != "wrist_pitch"}, abs=1e-6)
    report = node.health_pub.messages[-1]
    flags = report.flags[REGISTRY.index("wrist_pitch")]
    assert flags & health.FLAG_NOT_FINITE and flags & health.FLAG_NOT_MEASURED
    assert report.link_state == health.LINK_OK


def test_a_frame_without_any_usable_value_is_not_published(node):
    feed(node, frame(0), frame(1, [math.nan] * len(INSIDE)))
    assert len(node.joint_pub) == 1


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
    node.recording = port_writer.RawRecording(str(tmp_path / "raw"), Reports(),
                                              wall_clock=lambda: 1.5e9)
    calls = iter([False, False, True])
    node.reader.chunks += [frame(0), frame(1)]
    node.spin(lambda: next(calls))
    assert node.reader.closed and node.recording._fd is None
    assert (tmp_path / "raw").read_bytes() == (port_writer.session_header(1.5e9)
                                               + frame(0) + frame(1))


def test_a_status_rate_that_is_not_positive_is_refused():
    settings = link_settings.load()
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    with pytest.raises(ValueError, match="status_rate"):
        serial_node.SerialNode(settings, REGISTRY, thresholds, SENSORS, ScriptedPort(), Recorder(),
                               Recorder(), Clock(), status_rate=0)


# -- the master arm's command ----------------------------------------------------------

AHEAD = [v + 0.01 for v in INSIDE]     # the command, 10 mrad (jaw: 10 mm) ahead


def test_command_frames_reach_raptor_command_and_not_raptor(node):
    feed(node, command(0, AHEAD), frame(0), command(1, AHEAD) + frame(1), frame(2))
    assert [p for _, p in node.joint_pub] == [pytest.approx(INSIDE, abs=1e-6)] * 3
    assert [p for _, p in node.command_pub] == [pytest.approx(AHEAD, abs=1e-6)] * 2
    assert [s.to_sec() for s, _ in node.command_pub] == pytest.approx([100.0, 100.02])
    message = node.command_pub.messages[0]
    assert message.name == list(REGISTRY.names)
    assert message is not node.joint_pub.messages[0]     # a JointState of its own
    assert node.rejected() == 0                          # delivered, not thrown away
    assert node.decoder.counters["commands"] == 2 and node.decoder.counters["frames"] == 3


def test_a_command_makes_the_tracking_error_finite(node):
    feed(node, *[frame(k) for k in range(5)])
    now = node.test_clock.t
    assert all(math.isnan(node.monitor.tracking_error(j, now)) for j in node.monitor.joints)
    feed(node, *[command(k, AHEAD) + frame(k) for k in range(5, 30)])   # > 1 status period
    now = node.test_clock.t
    errors = [node.monitor.tracking_error(j, now) for j in node.monitor.joints]
    assert errors == pytest.approx([0.01] * len(REGISTRY), abs=1e-6)
    assert list(node.health_pub.messages[-1].tracking_error) == pytest.approx(errors)


def test_a_command_takes_the_telemetrys_calibration():
    settings = link_settings.load({"port": "/dev/ttyTEST"})
    elbow = REGISTRY.index("elbow_pivot")
    settings["calibration"] = dict(settings["calibration"], elbow_pivot={
        "sign": -1, "scale": 2.0, "offset": 0.5})
    node = make_node(settings)
    feed(node, command(0, AHEAD) + frame(0))
    assert node.command_pub[0][1][elbow] == pytest.approx(-2.0 * AHEAD[elbow] + 0.5, abs=1e-6)
    assert node.joint_pub[0][1][elbow] == pytest.approx(-2.0 * INSIDE[elbow] + 0.5, abs=1e-6)
    error = node.monitor.tracking_error(node.monitor.joints[elbow], node.test_clock.t)
    assert error == pytest.approx(-2.0 * 0.01, abs=1e-6)


def test_a_command_with_a_nan_is_published_as_received_and_shows_no_pose(node):
    yaw = REGISTRY.index("wrist_yaw")
    unknown = list(AHEAD)
    unknown[yaw] = math.nan
    feed(node, command(0, AHEAD) + frame(0), command(1, unknown) + frame(1))
    assert math.isnan(node.command_pub[1][1][yaw])
    assert node.command_pub[1][1][:yaw] == pytest.approx(AHEAD[:yaw], abs=1e-6)
    assert len(node.joint_pub) == 2                  # the slave's poses go on as before
    node.publish_status(node.test_clock.t, force=True)
    report = node.health_pub.messages[-1]
    assert not report.flags[yaw] & health.FLAG_NOT_FINITE
    # the NaN is not a command: the joint keeps its last one
    assert report.tracking_error[yaw] == pytest.approx(0.01, abs=1e-6)


def frozen_run(node, with_commands):
    """1.5 s at 100 frames/s: the slave's wrist_yaw reads the same value throughout,
    every other joint too (sensors that hold at rest); the master commands wrist_yaw
    to move at 0.2 rad/s (20 lsb in 0.085 s), the other joints to stay."""
    yaw = REGISTRY.index("wrist_yaw")
    chunks = []
    for k in range(150):
        moving = list(INSIDE)
        moving[yaw] += 0.002 * k
        chunks.append((command(k, moving) if with_commands else b"") + frame(k))
    feed(node, *chunks)
    return node.health_pub.messages[-1], yaw


def test_a_joint_commanded_to_move_that_does_not_move_is_flagged_frozen(node):
    assert {model.at_rest for model in SENSORS.values()} == {"holds"}   # sensors.yaml
    report, yaw = frozen_run(node, with_commands=True)
    assert report.flags[yaw] & health.FLAG_FROZEN
    assert [name for name, flags in zip(report.name, report.flags)
            if flags & health.FLAG_FROZEN] == ["wrist_yaw"]


def test_without_commands_a_still_reading_that_holds_at_rest_is_not_frozen(node):
    report, _ = frozen_run(node, with_commands=False)
    assert not any(flags & health.FLAG_FROZEN for flags in report.flags)


# -- the raw recording (~record_raw) ---------------------------------------------------

class Reports(list):
    def __call__(self, level, message):
        self.append((level, message))


class FillsUp(object):
    """A file on a disk with room for `room` bytes: then every write raises ENOSPC."""

    def __init__(self, room):
        self.room, self.data, self.closed = room, b"", False

    def write(self, data):
        if len(self.data) + len(data) > self.room:
            raise OSError(errno.ENOSPC, "No space left on device")
        self.data += data

    def close(self):
        self.closed = True


def recording_node(recording):
    node = make_node()
    node.recording = recording
    return node


def diagnosed_recording(node):
    (task,) = [task for name, task in node.diagnostic_tasks() if name == "Raw recording"]
    return task(DiagnosticStatusWrapper())


def test_a_full_disk_stops_the_recording_and_the_poses_go_on():
    reports = Reports()
    disk = FillsUp(room=len(port_writer.session_header(0.0)) + 3 * len(frame(0)))
    node = recording_node(port_writer.RawRecording("/data/dive42.raw", reports, stream=disk))
    assert diagnosed_recording(node).level == DiagnosticStatus.OK
    feed(node, *[frame(k) for k in range(10)])       # the fourth frame does not fit
    assert len(node.joint_pub) == 10                  # every pose published all the same
    assert disk.data.endswith(frame(0) + frame(1) + frame(2)) and disk.closed
    stat = diagnosed_recording(node)
    assert stat.level == DiagnosticStatus.ERROR == severity.of_recording(
        severity.RECORDING_STOPPED)
    assert stat.message == "recording stopped: /data/dive42.raw: No space left on device"
    assert [level for level, _ in reports] == ["info", "error"]     # said once, not per frame
    node.poll()
    assert node.health_pub.messages[-1].link_state == health.LINK_OK   # the link is fine


def test_a_recording_that_cannot_be_opened_never_starts_and_the_node_runs(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_bytes(b"")
    for path, reason in [("/dev/full", "is not a regular file (a FIFO, a device or a "
                                       "directory): left untouched; give record_raw a "
                                       "new file"),                       # a device
                         (str(blocker / "dive.raw"), "Not a directory")]:  # root or not
        reports = Reports()
        node = recording_node(port_writer.RawRecording(path, reports))
        feed(node, frame(0), frame(1))
        assert len(node.joint_pub) == 2
        stat = diagnosed_recording(node)
        assert stat.level == DiagnosticStatus.ERROR
        assert stat.message == "recording not started: %s: %s" % (path, reason)
        assert reports == [("error", stat.message + "; the display goes on without it")]


def test_a_file_that_is_not_a_recording_is_left_untouched(tmp_path):
    notes = tmp_path / "dive42.raw"
    notes.write_bytes(b"the pilot's notes\n")
    node = recording_node(port_writer.RawRecording(str(notes), Reports()))
    feed(node, frame(0))
    assert notes.read_bytes() == b"the pilot's notes\n"
    assert "does not start with a raptor_viz session header" in diagnosed_recording(node).message
    assert len(node.joint_pub) == 1


def test_a_planted_link_fifo_or_empty_file_is_never_written_through(tmp_path):
    """Issue 20: record_raw appended to whatever the path was. A symbolic link (to a
    victim file, or to an earlier recording), a FIFO and an empty file are refused and
    left as they were; the display goes on."""
    victim = tmp_path / "victim"
    victim.write_bytes(b"someone else's\n")
    earlier = tmp_path / "earlier.raw"
    earlier.write_bytes(port_writer.session_header(1.0))
    fifo = tmp_path / "fifo.raw"
    os.mkfifo(str(fifo))
    empty = tmp_path / "empty.raw"
    empty.write_bytes(b"")
    cases = [(victim, "is a symbolic link"), (earlier, "is a symbolic link")]
    for target, reason in cases:
        link = tmp_path / ("link_to_" + target.name)
        link.symlink_to(target)
        before = target.read_bytes()
        node = recording_node(port_writer.RawRecording(str(link), Reports()))
        feed(node, frame(0))
        assert target.read_bytes() == before
        assert reason in diagnosed_recording(node).message
        assert len(node.joint_pub) == 1
    for path, reason in [(fifo, "is not a regular file"),
                         (empty, "does not start with a raptor_viz session header")]:
        node = recording_node(port_writer.RawRecording(str(path), Reports()))
        feed(node, frame(0))
        assert reason in diagnosed_recording(node).message
    assert empty.read_bytes() == b""
    fresh = tmp_path / "new.raw"
    node = recording_node(port_writer.RawRecording(str(fresh), Reports(), wall_clock=lambda: 3.0))
    feed(node, frame(0))
    node.close()
    assert fresh.read_bytes() == port_writer.session_header(3.0) + frame(0)
    assert oct(fresh.stat().st_mode & 0o777) == oct(0o644 & ~current_umask())


def current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_each_start_appends_a_session_of_its_own(tmp_path):
    path = str(tmp_path / "dive42.raw")
    first = recording_node(port_writer.RawRecording(path, Reports(), wall_clock=lambda: 1.0))
    feed(first, frame(0), frame(1)[:20])             # killed in the middle of a frame
    first.close()
    again = port_writer.RawRecording(path, Reports(), wall_clock=lambda: 2.0)
    second = recording_node(again)
    feed(second, frame(0))
    second.close()
    assert again.appended and diagnosed_recording(second).level == DiagnosticStatus.OK
    assert open(path, "rb").read() == (
        port_writer.session_header(1.0) + frame(0) + frame(1)[:20]
        + port_writer.session_header(2.0) + frame(0))


def test_a_reopened_port_is_marked_in_the_recording(tmp_path):
    path = str(tmp_path / "dive42.raw")
    node = recording_node(port_writer.RawRecording(path, Reports(), wall_clock=lambda: 1.0))
    feed(node, frame(0), frame(1)[:20])
    node.reader.opened_count = 2                      # unplugged and back
    feed(node, frame(2))
    node.close()
    assert open(path, "rb").read() == (port_writer.session_header(1.0) + frame(0)
                                       + frame(1)[:20] + b"\x00" + frame(2))


def test_no_recording_asked_for_no_recording_status(node):
    assert "Raw recording" not in [name for name, _ in node.diagnostic_tasks()]


def test_the_launchs_recording_path_wins_over_a_parameter_set_later():
    """display.launch gives --record-raw: a ~record_raw set behind a running launch does
    not move the recording of a respawned node."""
    from raptor_viz.nodes.serial_node import record_raw_path
    assert record_raw_path(["node", "--record-raw", "/data/dive.raw"], "/etc/x") == "/data/dive.raw"
    assert record_raw_path(["node"], "/data/by_param.raw") == "/data/by_param.raw"
    assert record_raw_path(["node", "--record-raw"], "/etc/x") == ""


# -- raptor/latest: the newest pose at the display's rate --------------------------------

class TimedRecorder(Recorder):
    """A Recorder that also notes the clock's time of each publish()."""

    def __init__(self, clock):
        Recorder.__init__(self)
        self.clock, self.sent_at = clock, []

    def publish(self, message):
        Recorder.publish(self, message)
        self.sent_at.append(self.clock.t)


def latest_node(rate_hz=30.0):
    settings = link_settings.load({"port": "/dev/ttyTEST", "latest_rate_hz": rate_hz})
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    clock = Clock()
    made = serial_node.SerialNode(settings, REGISTRY, thresholds, SENSORS, ScriptedPort(),
                                  Recorder(), Recorder(), clock,
                                  latest_publisher=TimedRecorder(clock))
    made.test_clock = clock
    return made


def test_raptor_latest_carries_the_newest_frame_at_most_its_rate_and_never_an_older_one():
    """500 frames/s for 0.2 s into a 30 Hz raptor/latest: every frame on raptor, on
    raptor/latest one each 1/30 s at most, and after the burst the last frame itself,
    within one period, not a frame before it."""
    node = latest_node(30.0)
    for sequence in range(100):
        feed(node, frame(sequence, [0.001 * sequence] + INSIDE[1:]), dt=0.002)
    last_frame_at = node.test_clock.t - 0.002
    for _ in range(20):                                       # polls with nothing to read
        feed(node, b"", dt=0.005)
    assert len(node.joint_pub) == 100
    sent = node.latest_pub.sent_at
    assert all(b - a >= 1 / 30.0 - 1e-9 for a, b in zip(sent, sent[1:]))
    assert 6 <= len(sent) <= 8                                # 0.2 s at 30 Hz, plus the last
    assert sent[-1] - last_frame_at <= 1 / 30.0 + 0.005       # one period and one poll
    stamps = [stamp.to_sec() for stamp, _ in node.latest_pub]
    assert stamps[-1] == pytest.approx(last_frame_at)         # the last frame, as received
    assert node.latest_pub[-1][1][0] == pytest.approx(0.099, abs=1e-6)
    # each one is the frame of its stamp, as on raptor
    on_raptor = {stamp.to_sec(): position for stamp, position in node.joint_pub}
    assert all(on_raptor[s.to_sec()] == p for s, p in node.latest_pub)


def test_raptor_latest_follows_a_slow_link_frame_for_frame():
    node = latest_node(30.0)
    feed(node, frame(0), frame(1), frame(2), dt=0.1)          # 10 frames/s
    assert len(node.latest_pub) == len(node.joint_pub) == 3


def test_a_bad_latest_rate_is_one_line_naming_the_parameter():
    with pytest.raises(Exception) as raised:
        link_settings.load({"latest_rate_hz": 0})
    assert "latest_rate_hz" in str(raised.value)


class ClockedPort(ScriptedPort):
    """A port whose reads wait on the test clock: each returns the next frame if it comes
    within the timeout asked (the clock moved to its arrival), else nothing after the
    whole timeout, as a tty's poll does, and never less than MIN_READ_S."""

    #: The clock's resolution: rospy.Time keeps nanoseconds. A read of the 1e-10 s left
    #: before a frame was due moved the float clock by less than that, the node saw the
    #: same time again, and polled 3.2 million times (6 s) for 2 s of frames; now 669.
    MIN_READ_S = 1e-9

    def __init__(self, clock, arrivals):
        ScriptedPort.__init__(self)
        self.clock, self.arrivals = clock, list(arrivals)    # [(time, bytes)]

    def read(self, timeout):
        if self.arrivals and self.arrivals[0][0] <= self.clock.t + timeout:
            at, data = self.arrivals.pop(0)
            self.clock.t = max(self.clock.t, at)
            return data
        self.clock.t += max(timeout, self.MIN_READ_S)
        return b""


def test_frames_at_the_latest_rate_all_reach_raptor_latest_despite_jitter():
    """100 frames/s into a 100 Hz raptor/latest, each frame up to 0.3 ms early or late:
    every frame goes on, none held longer than the jitter. Before the read was bounded by
    the throttle (link/newest.py wait_s), a frame that came a little early was held until
    the next frame's read and replaced by it: 84 of 100 a second (bench, issue 21)."""
    node = latest_node(100.0)
    clock = node.test_clock
    jitter = [0.0003, -0.0003, 0.0001, -0.0002, 0.0, 0.0002, -0.0001]
    arrivals = [(100.0 + 0.01 * i + jitter[i % len(jitter)],
                 frame(i, [0.001 * i] + INSIDE[1:])) for i in range(200)]
    node.reader = ClockedPort(clock, arrivals)
    while node.reader.arrivals or clock.t < arrivals[-1][0] + 0.02:
        node.poll()
    assert len(node.joint_pub) == 200
    assert len(node.latest_pub) == 200
    held = [sent - stamp.to_sec() for (stamp, _), sent
            in zip(node.latest_pub, node.latest_pub.sent_at)]
    assert max(held) <= 0.0006 + 1e-6   # rospy.Time keeps nanoseconds

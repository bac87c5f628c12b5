"""One meaning per severity: /diagnostics (raptor_serial_node), the 3D view
(raptor_health_markers) and the console (table rows, banner) show the level and colour
of link.severity for every flag, every link state and every state of the raw recording
(docs/health.md's table is generated from it: test/dev/test_doc_tables.py)."""
import collections

import pytest
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
from diagnostic_updater import DiagnosticStatusWrapper

from conftest import expand_xacro
from raptor_viz.console import link_banner, ros_bridge, table_model
from raptor_viz.display import health_markers
from raptor_viz.link import health, port_writer, settings as link_settings, severity
from raptor_viz.model import data_files, joints, urdf_model
from raptor_viz.nodes import serial_node

REGISTRY = joints.load()
SENSORS = health.sensors_from_yaml(data_files.load_yaml("sensors.yaml"), REGISTRY)
URDF = urdf_model.UrdfModel(expand_xacro())
JOINT = "wrist_pitch"
NOW = 50.0
Report = collections.namedtuple("Report", "link_state last_frame_age name position flags")


pytestmark = pytest.mark.usefixtures("ros_wall_clock")


class FixedMonitor(object):
    """Stands in for the health monitor: the snapshot says what the test wants."""

    def __init__(self, link_state, flags):
        self.link_state, self.flags = link_state, flags

        self.joints = [collections.namedtuple("J", "sensor")(SENSORS[n]) for n in REGISTRY]

    def take_worst_link(self, now):
        return self.link_state

    def take_worst_flags(self, index, now):
        return self.snapshot(now).joints[index].flags

    def snapshot(self, now):
        return health.LinkSnapshot(
            link_state=self.link_state, frame_rate=100.0, frames=10, dropped=0, restarts=0,
            last_frame_age=0.5, stale_after=0.03,
            joints=tuple(health.JointSnapshot(
                name=n, position=0.1, flags=self.flags if n == JOINT else 0, margin=0.5,
                unchanged_for=0.0, measured_age=0.0, events=0, tracking_error=float("nan"))
                for n in REGISTRY))


class OpenReader(object):
    """Stands in for the port reader: open, never lost."""
    is_open, opened_count, failed_attempts, silent_reconnects, last_problem = (
        True, 1, 0, 0, None)

    def close(self):
        pass


def make_node(recording=None):
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    return serial_node.SerialNode(link_settings.load(), REGISTRY, thresholds, SENSORS,
                                  OpenReader(), None, None, lambda: rospy.Time.from_sec(NOW),
                                  recording)


def diagnostics(link_state=health.LINK_OK, flags=0):
    """(link level, joint level) that raptor_serial_node puts on /diagnostics."""
    node = make_node()
    node.monitor = FixedMonitor(link_state, flags)
    link = node.diagnose_link(DiagnosticStatusWrapper()).level
    joint = node.diagnose_joint(DiagnosticStatusWrapper(), REGISTRY.index(JOINT)).level
    return link, joint


def marker_colours(link_state=health.LINK_OK, flags=0):
    report = Report(link_state, 0.5, list(REGISTRY.names), [0.1] * len(REGISTRY),
                    [flags if n == JOINT else 0 for n in REGISTRY.names])
    # The colour's hue is the level's; its opacity is the style (see-through: not measured).
    return {h.color[:3] for h in health_markers.highlights(report, URDF)}


def console_row(flags):
    report = table_model.HealthReport(
        received_at=NOW, link_state=health.LINK_OK, link_message="ok", frame_rate=100.0,
        last_frame_age=0.01, frames=1, dropped=0, rejected=0,
        joints={n: (flags if n == JOINT else 0, 0.5, 0.0) for n in REGISTRY})
    return table_model.joint_row(JOINT, REGISTRY[JOINT], (NOW, 0.1), report, NOW)


def console_banner(link_state):
    report = table_model.HealthReport(
        received_at=NOW, link_state=link_state, link_message="x", frame_rate=100.0,
        last_frame_age=0.01, frames=1, dropped=0, rejected=0, joints={})
    return table_model.link_status(report, NOW)


def test_the_levels_are_diagnostic_msgs_levels():
    assert (severity.OK, severity.WARN, severity.ERROR) == (
        DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR)


def test_every_flag_has_a_level():
    assert set(severity.FLAG_LEVELS) == set(health.FLAG_NAMES)
    assert severity.of_flags(0) == severity.OK
    assert severity.of_flags(1 << 12) == severity.ERROR     # unknown is not healthy


@pytest.mark.parametrize("flag", list(health.FLAG_NAMES), ids=list(health.FLAG_NAMES.values()))
def test_one_flag_has_one_level_on_diagnostics_in_rviz_and_in_the_console(flag):
    level = severity.FLAG_LEVELS[flag]
    assert diagnostics(flags=flag)[1] == level
    assert marker_colours(flags=flag) == {severity.rgba(level)[:3]}
    row = console_row(flag)
    assert row.level == level
    assert table_model.LEVEL_COLOURS[row.level][0] == severity.HEX[level]


@pytest.mark.parametrize("state", list(severity.LINK_LEVELS),
                         ids=[health.LINK_NAMES[s] for s in severity.LINK_LEVELS])
def test_one_link_state_has_one_level_everywhere(state):
    level = severity.LINK_LEVELS[state]
    assert diagnostics(link_state=state)[0] == level
    colours = marker_colours(link_state=state)
    assert colours == (set() if level == severity.OK else {severity.rgba(level)[:3]})
    assert console_banner(state).level == level


def recording_in(state, tmp_path):
    """A RawRecording in `state`: writing to a file, or stopped by a full disk."""
    path = str(tmp_path / "dive.raw") if state == severity.RECORDING_ON else "/dev/full"
    return port_writer.RawRecording(path, lambda level, message: None)


@pytest.mark.parametrize("state", list(severity.RECORDING_LEVELS))
def test_one_recording_state_has_one_level_on_diagnostics_and_in_the_console(state,
                                                                             tmp_path):
    level = severity.RECORDING_LEVELS[state]
    node = make_node(recording_in(state, tmp_path))
    (task,) = [task for name, task in node.diagnostic_tasks() if name == "Raw recording"]
    stat = task(DiagnosticStatusWrapper())
    assert stat.level == level
    status = ros_bridge.RecordingStatus(stat.level, stat.message, NOW)
    assert link_banner.recording_text(status, NOW)[2] == level
    node.close()


def test_clearance_has_the_same_levels_and_colours_and_its_docs_table_says_so():
    """Clearance (docs/clearance.md, "What each severity means") uses this table: its
    levels are these numbers, the message's constants are the same, and rviz colours them
    as the health warnings. (The docs' tables are generated: test/dev/test_doc_tables.py.)"""
    from raptor_viz.clearance import thresholds
    from raptor_viz.display import clearance_markers
    from raptor_viz.msg import Clearance
    limits = thresholds.load()
    assert (Clearance.OK, Clearance.WARN, Clearance.ERROR) == (
        severity.OK, severity.WARN, severity.ERROR)
    cases = [(-0.01, False, severity.ERROR), (limits.contact_distance_m, False, severity.ERROR),
             (limits.warn_distance_m / 2, False, severity.WARN),
             (limits.warn_distance_m, False, severity.OK),
             (limits.self_warn_distance_m / 2, True, severity.WARN),
             (limits.self_warn_distance_m, True, severity.OK)]
    for distance, self_pair, level in cases:
        assert thresholds.level(distance, limits, self_pair) == level, (distance, self_pair)
        colour = clearance_markers.color_of(level, alpha=0.85)
        assert colour == (None if level == severity.OK else severity.rgba(level))

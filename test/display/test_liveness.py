"""display.liveness: a part that stops reporting is named, and only then."""
import math

import pytest

from raptor_viz.display import liveness
from raptor_viz.link import severity

SETTINGS = liveness.load()


class Clock(object):
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


@pytest.fixture
def clock():
    return Clock()


def test_the_package_file_loads_with_its_units():
    assert SETTINGS.report_period_s == 0.5
    assert SETTINGS.silent_after_s >= 2 * SETTINGS.report_period_s
    # the promise of issue 20: named within 2 s of the last report
    assert SETTINGS.silent_after_s + 1.0 / SETTINGS.check_rate_hz < 2.0


@pytest.mark.parametrize("name, node", [
    ("raptor_clearance: Clearance", "raptor_clearance"),
    ("ns/raptor_clearance: Clearance", "raptor_clearance"),
    ("raptor_serial_node: Link: serial", "raptor_serial_node"),
    ("Clearance", None), (": x", None), ("", None)])
def test_a_status_names_its_node(name, node):
    assert liveness.node_of(name) == node


def test_a_part_reporting_on_time_is_never_silent(clock):
    watch = liveness.Liveness(SETTINGS, ["raptor_clearance"], wall=clock)
    for _ in range(100):
        watch.on_status("raptor_clearance: Clearance")
        clock.now += SETTINGS.silent_after_s   # late by two periods, still not silent
        assert watch.silences() == []


def test_a_part_that_stops_is_named_with_what_is_lost(clock):
    watch = liveness.Liveness(SETTINGS, ["raptor_clearance"], wall=clock)
    watch.on_status("raptor_clearance: Clearance")
    clock.now += SETTINGS.silent_after_s + 0.01
    (silence,) = watch.silences()
    assert silence.node == "raptor_clearance" and silence.level == severity.ERROR
    assert silence.text == "CLEARANCE NOT CHECKED: raptor_clearance silent for 1.5 s"
    level, message = liveness.summary(watch.silences(), watch.watched())
    assert level == severity.ERROR and "a contact would not be shown" in message
    watch.on_status("raptor_clearance: Seabed")      # back (respawned)
    assert watch.silences() == []


def test_an_expected_part_never_heard_is_silent_from_the_start(clock):
    watch = liveness.Liveness(SETTINGS, ["raptor_camera"], wall=clock)
    clock.now += 1.0
    assert watch.silences() == []
    clock.now += 1.0
    assert [s.node for s in watch.silences()] == ["raptor_camera"]


def test_other_nodes_are_not_watched_and_cannot_grow_the_table(clock):
    watch = liveness.Liveness(SETTINGS, [], wall=clock)
    for index in range(1000):
        watch.on_status("someone_%d: x" % index)
    watch.on_status("raptor_tracer: Trace")
    assert watch.watched() == ["raptor_tracer"]


def test_a_part_that_stays_down_is_named_with_its_reason(clock):
    watch = liveness.Liveness(SETTINGS, [], wall=clock)
    watch.on_status("raptor_clearance: Stopped", severity.ERROR,
                    "config/vehicle/x.yaml: vehicle.shapes[0].size must be > 0")
    (silence,) = watch.silences()
    assert math.isnan(silence.seconds)
    assert silence.text == ("CLEARANCE NOT CHECKED: raptor_clearance stopped: "
                            "config/vehicle/x.yaml: vehicle.shapes[0].size must be > 0")


def test_tf_behind_the_joint_states_is_named(clock):
    watch = liveness.Liveness(SETTINGS, [], wall=clock)
    lag = liveness.TfLag()
    for step in range(100):
        lag.on_joint_state(1000.0 + 0.01 * step)
        lag.on_tf(1000.0 + 0.01 * step - 0.05)     # healthy: 50 ms behind at most
    watch.tf_lag = lag.lag()
    assert watch.silences() == []
    for step in range(100, 200):
        lag.on_joint_state(1000.0 + 0.01 * step)   # tf stopped at 1000.94
    watch.tf_lag = lag.lag()
    (silence,) = watch.silences()
    assert silence.node == liveness.TF
    assert silence.text.startswith("POSE NOT CURRENT: tf 1.0 s behind the joint states")


def test_no_tf_at_all_counts_from_the_first_joint_state():
    lag = liveness.TfLag()
    lag.on_joint_state(500.0)
    lag.on_joint_state(502.0)
    assert lag.lag() == pytest.approx(2.0)
    lag.on_joint_state(1.0)          # a bag played again: count anew
    assert lag.lag() == 0.0


def test_a_part_not_heard_yet_is_starting_then_silent(clock):
    watch = liveness.Liveness(SETTINGS, ["raptor_clearance", "raptor_tracer"], wall=clock)
    clock.now += SETTINGS.silent_after_s + 0.1
    watch.on_status("raptor_tracer: Trace")
    (silence,) = watch.silences()
    assert silence.level == severity.WARN and silence.reason == liveness.STARTING
    assert silence.text == "CLEARANCE NOT CHECKED: raptor_clearance not heard yet (starting, 1.6 s)"
    assert liveness.summary(watch.silences(), watch.watched())[0] == severity.WARN
    clock.now += SETTINGS.start_grace_s
    watch.on_status("raptor_tracer: Trace")
    (silence,) = watch.silences()
    assert silence.level == severity.ERROR and "raptor_clearance silent for" in silence.text


def test_two_sources_on_the_joint_states_are_a_fault_of_their_own(clock):
    watch = liveness.Liveness(SETTINGS, [], wall=clock)
    message = ("two sources on /raptor: /raptor_serial_node and /intruder; tf follows "
               "/raptor_serial_node only")
    watch.on_status("raptor_state_publisher: Sources", severity.ERROR, message)
    (fault,) = watch.silences()
    assert fault.level == severity.ERROR and liveness.title_of(fault) == "TWO SOURCES"
    assert fault.text == ("TWO SOURCES on /raptor: /raptor_serial_node and /intruder; tf "
                          "follows /raptor_serial_node only")
    assert liveness.described(fault) == fault.text
    watch.on_status("raptor_state_publisher: Sources", severity.OK, "one source on /raptor")
    assert watch.silences() == []


def test_no_silence_costs_no_kinematics():
    """raptor_watch asks for its texts' anchors at each check, 10 times a second, nearly
    always with no silence to write: that answer needs no link poses (issue 21: 3 % of a
    core for the watcher at 500 frames/s)."""
    class NoPoses(object):
        links = ("base_link",)

        def link_poses(self, *_):
            raise AssertionError("link poses computed with no text to anchor")
    assert liveness.text_anchors(NoPoses(), {}, None, 0) == []

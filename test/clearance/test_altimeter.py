"""The altimeter's ranges (clearance/altimeter.py): which are used, which are ignored and
why, counted and logged once per reason per 10 s; and raptor_clearance's on_range and
"Seabed" status, which use it (issue 20: the frame was not checked, a NaN limit let every
range through, and a negative min_range with a negative range put the seabed above the
altimeter: a false contact)."""
import types

import diagnostic_updater
import pytest
import yaml
from sensor_msgs.msg import Range

from raptor_viz.clearance import altimeter, vehicle as vehicle_module
from raptor_viz.link import severity
from raptor_viz.model.data_errors import DataFileError

FRAME = "altimeter_link"
NAN, INF = float("nan"), float("inf")


def judged(range_m, min_range=0.1, max_range=50.0, frame_id=FRAME, expected=FRAME):
    return altimeter.judge(range_m, min_range, max_range, frame_id, expected)


# -- the rules ---------------------------------------------------------------------------

@pytest.mark.parametrize("range_m, min_range, max_range", [
    (3.0, 0.1, 50.0), (0.1, 0.1, 50.0), (50.0, 0.1, 50.0),      # the limits themselves count
    (0.0, 0.0, 50.0),                                           # landed: the skid on the seabed
])
def test_a_range_within_its_limits_in_the_altimeter_s_frame_is_used(range_m, min_range,
                                                                     max_range):
    assert judged(range_m, min_range, max_range) == (range_m, None, "")


@pytest.mark.parametrize("range_m, min_range, max_range, reason, text", [
    # the frame first: another sensor's range says nothing of this altimeter's
    (3.0, 0.1, 50.0, altimeter.FRAME, None),
    # limits that make no sense: with a NaN every comparison was false, and all passed
    (3.0, NAN, 50.0, altimeter.LIMITS, "min_range nan is not a finite number"),
    (3.0, 0.1, NAN, altimeter.LIMITS, "max_range nan is not a finite number"),
    (3.0, 0.1, INF, altimeter.LIMITS, "max_range inf is not a finite number"),
    (3.0, -INF, 50.0, altimeter.LIMITS, "min_range -inf is not a finite number"),
    # a negative min_range let a negative range through: the seabed above the altimeter
    (-0.5, -1.0, 50.0, altimeter.LIMITS, "min_range -1 is negative: a range is a distance"),
    (3.0, 5.0, 1.0, altimeter.LIMITS, "min_range 5 is above max_range 1"),
    # REP-117: nothing detected
    (NAN, 0.1, 50.0, altimeter.NO_ECHO, "range nan is not finite (nothing detected)"),
    (INF, 0.1, 50.0, altimeter.NO_ECHO, "range inf is not finite (nothing detected)"),
    (-INF, 0.1, 50.0, altimeter.NO_ECHO, "range -inf is not finite (nothing detected)"),
    (0.05, 0.1, 50.0, altimeter.NO_ECHO, "range 0.05 is outside its [0.1, 50] (nothing "
                                         "detected)"),
    (60.0, 0.1, 50.0, altimeter.NO_ECHO, "range 60 is outside its [0.1, 50] (nothing detected)"),
    (-0.5, 0.0, 50.0, altimeter.NO_ECHO, "range -0.5 is outside its [0, 50] (nothing detected)"),
])
def test_a_range_that_cannot_be_a_seabed_is_ignored_with_its_reason(range_m, min_range,
                                                                      max_range, reason, text):
    frame = "sonar_link" if reason == altimeter.FRAME else FRAME
    verdict = judged(range_m, min_range, max_range, frame_id=frame)
    assert verdict.range_m is None and verdict.reason == reason
    assert verdict.text == (text or "frame 'sonar_link' is not the altimeter's "
                                    "'altimeter_link' (the vehicle file's altimeter.frame_id)")


def test_the_frame_is_judged_first_and_not_at_all_when_none_is_given():
    assert judged(NAN, NAN, NAN, frame_id="").reason == altimeter.FRAME
    assert judged(NAN, NAN, 50.0).reason == altimeter.LIMITS      # limits before the range
    for frame in ("", "sonar_link", FRAME):                        # no frame given: any
        assert judged(3.0, frame_id=frame, expected=None) == (3.0, None, "")


def test_the_filter_counts_by_reason_and_logs_each_reason_once_per_period():
    check = altimeter.RangeFilter(FRAME, log_period_s=10.0)
    assert list(check.ignored) == list(altimeter.REASONS) and check.last_ignored is None
    logged = []
    for second in range(25):                         # a bad range of each kind every second
        for range_m, min_range, frame in ((3.0, 0.1, "sonar"), (3.0, NAN, FRAME),
                                          (NAN, 0.1, FRAME)):
            verdict = check.judge(range_m, min_range, 50.0, frame)
            if check.due(verdict.reason, 100.0 + second):
                logged.append((second, verdict.reason))
    assert check.ignored == {altimeter.NO_ECHO: 25, altimeter.FRAME: 25, altimeter.LIMITS: 25}
    assert logged == [(s, r) for s in (0, 10, 20) for r in (altimeter.FRAME, altimeter.LIMITS,
                                                             altimeter.NO_ECHO)]
    assert check.last_ignored == "range nan is not finite (nothing detected)"
    assert check.judge(3.0, 0.1, 50.0, FRAME) == (3.0, None, "")
    assert sum(check.ignored.values()) == 75                       # a good one is not counted
    assert check.frame_text() == FRAME
    assert altimeter.RangeFilter().frame_text().startswith("not checked")


# -- the vehicle file names the frame -----------------------------------------------------

def test_the_vehicle_file_s_altimeter_may_name_its_frame(tmp_path):
    assert vehicle_module.load().altimeter_frame_id is None          # the example gives none
    document = yaml.safe_load(open(vehicle_module.default_path(), encoding="utf-8"))
    document["vehicle"]["altimeter"]["frame_id"] = FRAME
    path = tmp_path / "rov.yaml"
    path.write_text(yaml.safe_dump(document))
    assert vehicle_module.load(str(path)).altimeter_frame_id == FRAME
    document["vehicle"]["altimeter"]["frame_id"] = 3
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(DataFileError) as error:
        vehicle_module.load(str(path))
    assert str(error.value) == "%s: vehicle.altimeter.frame_id must be a text, not 3" % path


# -- raptor_clearance's on_range and "Seabed" ---------------------------------------------

@pytest.fixture
def node_module(ros_wall_clock):
    from raptor_viz.nodes import clearance
    return clearance


class Clock(object):
    def __init__(self, now):
        self.now = now

    def __call__(self):
        return self.now


def make_node(clearance, frame_id=FRAME, offset=-1.0):
    """A ClearanceNode for its altimeter alone: no engine is needed to judge ranges."""
    vehicle = vehicle_module.load()._replace(altimeter_frame_id=frame_id)
    engines = types.SimpleNamespace(full=None, joint_names=["shoulder_azimuth"])
    clock, wall = Clock(100.0), Clock(5000.0)
    node = clearance.ClearanceNode(engines, None, None, clock, None, 100.0, vehicle,
                                   altimeter=("altimeter", offset, 2.0), wall=wall)
    return node, clock, wall


def a_range(range_m, min_range=0.1, max_range=50.0, frame_id=FRAME):
    message = Range(range=range_m, min_range=min_range, max_range=max_range)
    message.header.frame_id = frame_id
    return message


def seabed_status(node):
    stat = diagnostic_updater.DiagnosticStatusWrapper()
    node.diagnose_seabed(stat)
    return stat, dict((v.key, v.value) for v in stat.values)


def test_a_range_of_another_frame_places_no_seabed_and_the_status_says_why(node_module):
    node, _, _ = make_node(node_module)
    node.on_range(a_range(0.3, frame_id="sonar_link"))
    assert node.seabed is None and node.ranges_ignored == 1
    stat, values = seabed_status(node)
    assert stat.level == severity.WARN
    assert stat.message == (
        "no valid range from altimeter yet: seabed not checked; 1 ranges ignored, the last: "
        "frame 'sonar_link' is not the altimeter's 'altimeter_link' (the vehicle file's "
        "altimeter.frame_id)")
    assert values["Ranges ignored (not in the altimeter's frame)"] == "1"
    assert values["Ranges ignored (not finite or outside min..max)"] == "0"
    assert values["Altimeter frame"] == FRAME
    node.on_range(a_range(0.3))
    assert node.seabed[:2] == (pytest.approx(1.3), pytest.approx(0.3))
    stat, values = seabed_status(node)
    assert stat.level == severity.OK and "1.30 m below base_link" in stat.message
    assert values["Last range ignored"].startswith("frame 'sonar_link'")


def test_a_negative_range_within_negative_limits_is_no_seabed_above_base_link(node_module):
    node, _, _ = make_node(node_module, offset=0.1)
    node.on_range(a_range(-0.5, min_range=-1.0))     # was a seabed 0.6 m above base_link
    assert node.seabed is None
    node.on_range(a_range(0.4, min_range=NAN))       # NaN limits let anything through
    assert node.seabed is None
    _, values = seabed_status(node)
    assert values["Ranges ignored (min_range or max_range not finite, negative or crossed)"] \
        == "2"
    assert values["Last range ignored"] == "min_range nan is not a finite number"


def test_one_log_line_per_reason_per_10_s(node_module, monkeypatch):
    lines = []
    monkeypatch.setattr(node_module.rospy, "logwarn", lines.append)
    node, _, wall = make_node(node_module)
    for _ in range(5):
        node.on_range(a_range(0.3, frame_id="sonar_link"))
        node.on_range(a_range(0.3, max_range=NAN))
        node.on_range(a_range(NAN))
        wall.now += 1.0
    assert lines == [
        "altimeter: range ignored: frame 'sonar_link' is not the altimeter's 'altimeter_link' "
        "(the vehicle file's altimeter.frame_id) (1 so far for this reason)",
        "altimeter: range ignored: max_range nan is not a finite number (1 so far for this "
        "reason)",
        "altimeter: range ignored: range nan is not finite (nothing detected) (1 so far for "
        "this reason)"]
    wall.now += 5.0                                   # 10 s after the first lines
    node.on_range(a_range(0.3, frame_id="sonar_link"))
    assert len(lines) == 4 and lines[-1].endswith("(6 so far for this reason)")
    assert node.ranges_ignored == 16 and node.ranges == 16


def test_without_a_frame_in_the_vehicle_file_any_frame_is_taken_and_that_is_said(node_module):
    node, _, _ = make_node(node_module, frame_id=None)
    node.on_range(a_range(0.3, frame_id=""))
    assert node.seabed[0] == pytest.approx(1.3)
    _, values = seabed_status(node)
    assert values["Altimeter frame"] == ("not checked (the vehicle file gives no "
                                         "altimeter.frame_id)")


@pytest.mark.parametrize("offset", [1e300, -20.5])
def test_the_offset_param_has_the_vehicle_file_s_bound(node_module, offset):
    with pytest.raises(ValueError) as error:
        node_module.altimeter_settings("altimeter", offset, None, 2.0)
    assert str(error.value) == ("~altimeter_offset_m must be within 20 m of base_link, as a "
                                "vehicle file's altimeter.offset_m, not %r" % offset)
    assert node_module.altimeter_settings("altimeter", -20.0, None, 2.0) == (
        "altimeter", -20.0, 2.0)

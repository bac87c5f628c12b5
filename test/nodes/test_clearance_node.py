"""raptor_clearance without a master: the package's arm, hulls, matrix and default
vehicle, driven with joint states and altimeter ranges; what it publishes on
raptor/clearance, raptor/clearance_markers and /diagnostics, and that it keeps up."""
import math
import os
import subprocess
import sys
import threading
import time

import diagnostic_updater
import numpy as np
import pytest
import rospy
from sensor_msgs.msg import JointState, Range
from visualization_msgs.msg import Marker

from clearance import scene   # test/clearance/scene.py (test/ is on the path, as for conftest)
from conftest import expand_xacro
from raptor_viz.clearance import allowed, arm_geometry, builder
from raptor_viz.clearance import thresholds, vehicle as vehicle_module
from raptor_viz.link import severity
from raptor_viz.model import joints, transforms, urdf_model
from raptor_viz.nodes import clearance


pytestmark = pytest.mark.usefixtures("ros_wall_clock")

URDF = urdf_model.UrdfModel(expand_xacro())
LIMITS = thresholds.load()
VEHICLE = vehicle_module.load()
HULLS = arm_geometry.link_hulls(URDF, LIMITS.hull_part_gap_m)
ALLOWED = allowed.allowed_pairs(allowed.load())

# Poses found on the generated geometry and the default vehicle (docs/clearance.md):
CONTACT_VEHICLE = dict(shoulder_elevation=-120, wrist_pitch=50)   # jaws into the porch
CONTACT_SELF = dict(wrist_pitch=-20)                              # gripper into the turret
NEAR_VEHICLE = dict(shoulder_elevation=-88, wrist_pitch=50)       # jaw 43 mm above the porch
REACH_DOWN = dict(shoulder_elevation=-90, elbow_pivot=45)         # jaw tip 0.55 m below base
# topic, offset (the altimeter 0.1 m above base_link), timeout (s, clearance.yaml's)
ALTIMETER = ("altimeter", 0.1, LIMITS.altimeter_timeout_s)
RANGE_M = 0.6     # seabed 0.6 m below the altimeter, 0.5 m below base_link (0.35 below the base)


class Recorder(list):
    def publish(self, message):
        self.append(message)


class Clock(object):
    def __init__(self, now=100.0):
        self.now = now

    def __call__(self):
        return self.now


def make_node(with_vehicle=True, altimeter=(None, None, None), **kwargs):
    vehicle = VEHICLE if with_vehicle else None
    engines = builder.Engines(URDF, HULLS, LIMITS, ALLOWED, vehicle)
    published, markers, clock = Recorder(), Recorder(), Clock()
    node = clearance.ClearanceNode(engines, published, markers, clock, URDF, LIMITS.rate_hz,
                                   vehicle, altimeter=altimeter, **kwargs)
    return node, published, markers, clock


def joint_state(stamp, **degrees):
    positions = scene.pose(**degrees)
    message = JointState(name=list(positions), position=list(positions.values()))
    message.header.stamp = rospy.Time.from_sec(stamp)
    message._connection_header = {"callerid": "/raptor_serial_node"}
    return message


def evaluate(node, stamp, **degrees):
    node.on_joint_state(joint_state(stamp, **degrees))
    return node.evaluate_pending()


def altimeter_range(value, min_range=0.1, max_range=50.0):
    return Range(range=value, min_range=min_range, max_range=max_range)


def status(function):
    stat = diagnostic_updater.DiagnosticStatusWrapper()
    function(stat)
    return stat


def test_the_zero_pose_is_ok_stamped_as_measured_in_base_link():
    node, published, markers, _ = make_node()
    result = evaluate(node, 12.5)
    assert published == [result]
    assert result.header.stamp == rospy.Time.from_sec(12.5)
    assert result.header.frame_id == "base_link"
    assert result.level == severity.OK and result.min_distance > 0
    assert len(result.pairs) == len(node.engine.pairs) == 74
    assert result.vehicle == VEHICLE.name
    assert not result.seabed_checked and math.isnan(result.seabed_depth)
    assert status(node.diagnose).level == severity.OK
    # nothing drawn at rest: no permanent label in the arm, only the clear
    (array,) = markers
    namespaces = [m.ns for m in array.markers if m.action != Marker.DELETEALL]
    assert namespaces == []


def test_the_jaws_in_the_porch_are_an_error_naming_the_pair_everywhere():
    node, published, markers, _ = make_node()
    result = evaluate(node, 1.0, **CONTACT_VEHICLE)
    assert result.level == severity.ERROR and result.min_distance < 0
    assert (result.link_a, result.link_b) == ("wrist_yaw", "vehicle/porch")
    assert result.point_a.z == pytest.approx(result.point_b.z, abs=0.2)
    stat = status(node.diagnose)
    assert stat.level == severity.ERROR
    assert "wrist_yaw - vehicle/porch" in stat.message and "overlap" in stat.message
    drawn = {m.ns: m for m in markers[-1].markers if m.action != Marker.DELETEALL}
    assert set(drawn) == {"clearance_line", "clearance_text", "clearance_links",
                          "clearance_vehicle"}
    red = severity.rgba(severity.ERROR)[:3]
    assert drawn["clearance_links"].header.frame_id == "wrist_yaw"
    assert drawn["clearance_links"].frame_locked
    assert (drawn["clearance_links"].color.r, drawn["clearance_links"].color.g,
            drawn["clearance_links"].color.b) == pytest.approx(red)
    porch = drawn["clearance_vehicle"]
    assert porch.type == Marker.CUBE and porch.pose.position.z == pytest.approx(-0.17)
    # the pose is published as it came: the node never alters it
    assert drawn["clearance_line"].header.stamp == rospy.Time.from_sec(1.0)


def test_each_marker_array_starts_with_a_delete_all_in_base_link():
    # rviz applies an unframed DELETEALL at once but queues framed markers for its next
    # frame: the unframed one of an array that follows within a frame runs before the
    # previous array's markers are added, and they stay drawn (a red link after the
    # contact ended). Framed, it is queued in order with them.
    node, _, markers, _ = make_node()
    for stamp, pose in ((1.0, CONTACT_VEHICLE), (1.01, {}), (1.02, CONTACT_SELF)):
        evaluate(node, stamp, **pose)
    assert len(markers) == 3
    for array in markers:
        first = array.markers[0]
        assert first.action == Marker.DELETEALL and first.header.frame_id == "base_link"
        assert all(m.action != Marker.DELETEALL for m in array.markers[1:])


def test_the_gripper_in_the_turret_is_a_self_contact_error():
    node, _, _, _ = make_node()
    result = evaluate(node, 1.0, **CONTACT_SELF)
    assert result.level == severity.ERROR
    assert (result.link_a, result.link_b) == ("azimuth", "gripper")


def test_within_the_warning_distance_of_the_vehicle_is_a_warning():
    node, _, markers, _ = make_node()
    result = evaluate(node, 1.0, **NEAR_VEHICLE)
    assert result.level == severity.WARN
    assert result.link_b == "vehicle/porch"
    assert 0 < result.min_distance < LIMITS.warn_distance_m
    stat = status(node.diagnose)
    assert stat.level == severity.WARN and "vehicle/porch" in stat.message
    assert "clearance_vehicle" in [m.ns for m in markers[-1].markers]


def test_an_altimeter_range_puts_a_seabed_and_reaching_down_into_it_is_an_error():
    node, _, markers, clock = make_node(altimeter=ALTIMETER)
    assert status(node.diagnose_seabed).level == severity.WARN     # configured, none yet
    node.on_range(altimeter_range(RANGE_M))
    calm = evaluate(node, 1.0)
    assert calm.seabed_checked and calm.seabed_depth == pytest.approx(0.5)
    assert calm.level == severity.OK and calm.seabed_age == pytest.approx(0.0)
    assert "seabed" in [p.b for p in calm.pairs]
    (plane,) = [m for m in markers[-1].markers if m.ns == "clearance_seabed"]
    assert plane.pose.position.z == pytest.approx(-0.5, abs=0.01)
    clock.now += 0.5
    hit = evaluate(node, 2.0, **REACH_DOWN)
    assert hit.level == severity.ERROR and hit.link_b == "seabed" and hit.min_distance < 0
    assert hit.seabed_age == pytest.approx(0.5)
    assert status(node.diagnose_seabed).level == severity.OK


def test_without_the_altimeter_the_same_reach_is_not_an_error():
    node, _, _, _ = make_node()
    result = evaluate(node, 2.0, **REACH_DOWN)
    assert result.level == severity.OK and not result.seabed_checked


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), 0.05, 60.0])
def test_a_range_that_is_not_a_number_or_out_of_its_bounds_is_ignored_and_counted(bad):
    node, _, _, _ = make_node(altimeter=ALTIMETER)
    node.on_range(altimeter_range(bad))
    result = evaluate(node, 2.0, **REACH_DOWN)
    assert not result.seabed_checked and result.level == severity.OK
    assert node.ranges_ignored == 1
    stat = status(node.diagnose_seabed)
    assert stat.level == severity.WARN
    assert dict((v.key, v.value) for v in stat.values)[
        "Ranges ignored (not finite or outside min..max)"] == "1"


def test_a_seabed_older_than_the_timeout_is_dropped_and_said_to_be():
    node, _, _, clock = make_node(altimeter=ALTIMETER)
    node.on_range(altimeter_range(RANGE_M))
    clock.now += ALTIMETER[2] + 0.1
    result = evaluate(node, 2.0, **REACH_DOWN)
    assert not result.seabed_checked and result.level == severity.OK
    stat = status(node.diagnose_seabed)
    assert stat.level == severity.WARN and "old" in stat.message


def test_nothing_yet_is_a_warning_and_an_unstamped_pose_is_refused():
    node, published, _, _ = make_node()
    assert status(node.diagnose).level == severity.WARN         # nothing yet
    node.on_joint_state(joint_state(0.0))
    assert node.evaluate_pending() is None and node.refused == 1 and not published


def test_without_the_jaw_as_the_thesis_publishers_the_jaws_are_left_out_and_said_to_be():
    node, published, _, _ = make_node()
    message = joint_state(2.0, **CONTACT_SELF)
    index = message.name.index("jaw")
    del message.name[index], message.position[index]
    node.on_joint_state(message)
    result = node.evaluate_pending()
    assert result.not_checked == ["jaw_left", "jaw_right"]
    assert result.not_checked_joints == ["jaw"]
    assert not {"jaw_left", "jaw_right"} & {n for p in result.pairs for n in (p.a, p.b)}
    # the rest of the arm is still checked: the gripper in the turret is still an error
    assert result.level == severity.ERROR and result.link_b == "gripper"
    stat = status(node.diagnose)
    assert ("clearance incomplete: jaw not measured (links not checked: jaw_left, jaw_right)"
            in stat.message)
    full = evaluate(node, 3.0, **CONTACT_SELF)
    assert full.not_checked == [] and len(full.pairs) == 74


def test_a_joint_that_is_not_a_number_leaves_out_the_links_it_moves():
    node, _, _, _ = make_node()
    message = joint_state(2.0, **CONTACT_VEHICLE)
    message.position[message.name.index("wrist_pitch")] = float("nan")
    node.on_joint_state(message)
    result = node.evaluate_pending()
    assert result.not_checked_joints == ["wrist_pitch"]
    assert set(result.not_checked) == builder.links_moved_by(URDF, ["wrist_pitch"]) & set(HULLS)
    assert "gripper" in result.not_checked and "forearm" not in result.not_checked


def test_a_pose_not_renewed_makes_the_status_say_how_old_it_is():
    node, _, _, clock = make_node()
    evaluate(node, 1.0)
    clock.now += clearance.POSE_TIMEOUT_S + 0.5
    stat = status(node.diagnose)
    assert stat.level == severity.WARN and "no pose for 1.5 s" in stat.message


def test_it_keeps_up_evaluating_at_most_rate_hz_and_always_the_newest_pose():
    node, published, _, _ = make_node()
    stop = threading.Event()
    worker = threading.Thread(target=node.run, args=(stop,))
    worker.start()
    start = time.monotonic()
    count = 1000
    try:
        for i in range(count):             # 1,000 poses in about 0.5 s
            node.on_joint_state(joint_state(1.0 + i * 0.002,
                                            elbow_pivot=90.0 * i / count))
            time.sleep(0.0005)
        fed = time.monotonic() - start
        deadline = time.monotonic() + 5.0
        while node.pending is not None and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.05)
        elapsed = time.monotonic() - start
    finally:
        stop.set()
        worker.join(5.0)
    stamps = [m.header.stamp.to_sec() for m in published]
    assert node.evaluated == len(published)
    assert len(published) <= LIMITS.rate_hz * elapsed + 1
    assert len(published) >= 0.5 * LIMITS.rate_hz * fed          # not far below either
    assert node.evaluated + node.dropped == count                 # each evaluated or dropped
    assert stamps == sorted(stamps) and len(set(stamps)) == len(stamps)
    assert stamps[-1] == pytest.approx(1.0 + (count - 1) * 0.002)   # the newest, last
    assert published[-1].poses_dropped == node.dropped


WITHOUT_ALTIMETER = VEHICLE._replace(altimeter_offset_m=None, path="/tmp/mine.yaml")


@pytest.mark.parametrize("topic, offset, vehicle, expected", [
    ("", None, None, (None, None, None)),
    ("", None, VEHICLE, (None, None, None)),            # the file's altimeter, not used
    ("altimeter", None, VEHICLE, ("altimeter", -1.0, LIMITS.altimeter_timeout_s)),
    ("altimeter", 0.1, WITHOUT_ALTIMETER, ("altimeter", 0.1, LIMITS.altimeter_timeout_s)),
    ("altimeter", -0.4, None, ("altimeter", -0.4, LIMITS.altimeter_timeout_s)),
])
def test_the_altimeter_is_placed_by_the_vehicle_file_or_else_the_param(topic, offset,
                                                                      vehicle, expected):
    assert clearance.altimeter_settings(topic, offset, vehicle,
                                        LIMITS.altimeter_timeout_s) == expected


@pytest.mark.parametrize("topic, offset, vehicle, message", [
    ("altimeter", 0.1, VEHICLE, r"~altimeter_offset_m \(0.1\) and .*generic_workclass.yaml's "
     r"altimeter.offset_m \(-1.0\) both place the altimeter"),
    ("", 0.1, VEHICLE, r"~altimeter_offset_m \(0.1\) and .*both place"),
    ("", 0.1, None, r"~altimeter_offset_m \(0.1\) is set but ~altimeter_topic is empty"),
    ("altimeter", None, None, r"~altimeter_topic \(altimeter\) needs the altimeter's height"),
    ("altimeter", None, WITHOUT_ALTIMETER, r"altimeter.offset_m in the vehicle file "
     r"\(/tmp/mine.yaml\), or ~altimeter_offset_m"),
    ("altimeter", float("nan"), None, r"~altimeter_offset_m must be a finite number, not nan"),
    ("altimeter", "0.1", None, r"~altimeter_offset_m must be a finite number, not '0.1'"),
    ("altimeter", True, None, r"~altimeter_offset_m must be a finite number, not True"),
])
def test_bad_altimeter_params_are_refused_in_one_line(topic, offset, vehicle, message):
    with pytest.raises(ValueError, match=message) as raised:
        clearance.altimeter_settings(topic, offset, vehicle, LIMITS.altimeter_timeout_s)
    assert "\n" not in str(raised.value)


def test_the_altimeter_timeout_param_is_refused_now_that_clearance_yaml_has_it():
    clearance.refuse_moved_params(lambda name: False)
    with pytest.raises(ValueError, match="~altimeter_timeout_s is not a parameter any more: "
                       "the value is config/raptor/clearance.yaml's altimeter_timeout_s"):
        clearance.refuse_moved_params(lambda name: name == "~altimeter_timeout_s")


def test_the_vehicle_param_is_a_name_in_config_vehicle_or_a_path():
    assert builder.vehicle_path("") is None
    assert builder.vehicle_path("generic_workclass") == vehicle_module.default_path()
    assert builder.vehicle_path("/tmp/mine.yaml") == "/tmp/mine.yaml"
    engines, _, vehicle = builder.build_engines(URDF, "generic_workclass")
    assert vehicle.name == VEHICLE.name and len(engines.full.pairs) == 74
    with pytest.raises(ValueError, match="no_such_rov.yaml"):
        builder.build_engines(URDF, "no_such_rov")


def test_the_registry_names_every_joint_the_engine_needs():
    # raptor_serial_node publishes the registry's names: with them nothing is left out
    node, _, _, _ = make_node()
    assert set(node.engines.joint_names) <= set(joints.load().names)


def test_the_seabed_depth_follows_the_newest_range():
    node, _, _, clock = make_node(altimeter=ALTIMETER)
    node.on_range(altimeter_range(RANGE_M))
    evaluate(node, 1.0)
    node.on_range(altimeter_range(1.6))
    result = evaluate(node, 2.0)
    assert result.seabed_depth == pytest.approx(1.5)
    assert np.isclose(node.engine.seabed_depth, 1.5)


def test_an_altimeter_below_base_link_puts_the_seabed_its_range_below_itself():
    # the default vehicle's altimeter is on the skid, 1.00 m below base_link: a range of
    # 0.3 m is a seabed 1.3 m below base_link (range + 1.00), not 0.7 m
    assert VEHICLE.altimeter_offset_m == pytest.approx(-1.0)
    node, _, markers, _ = make_node(altimeter=clearance.altimeter_settings(
        "altimeter", None, VEHICLE, LIMITS.altimeter_timeout_s))
    node.on_range(altimeter_range(0.3))
    result = evaluate(node, 1.0)
    assert result.seabed_depth == pytest.approx(1.3)
    (plane,) = [m for m in markers[-1].markers if m.ns == "clearance_seabed"]
    assert plane.pose.position.z == pytest.approx(-1.3, abs=0.01)
    assert "1.30 m below base_link" in status(node.diagnose_seabed).message


# -- the vehicle in the URDF (urdf/vehicle.xacro) is the vehicle the node checks --------
URDF_DIR = os.path.join(os.path.dirname(__file__), "..", "..", "urdf")


def arm_with_vehicle_urdf(tmp_path, vehicle_file):
    """The package's raptor.urdf.xacro with vehicle:= a vehicle file (tmp_path unused: the
    signature is the tests')."""
    result = subprocess.run(["xacro", os.path.join(os.path.abspath(URDF_DIR), "raptor.urdf.xacro"),
                             "vehicle:=%s" % os.path.abspath(vehicle_file)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    assert result.returncode == 0, result.stderr.decode()
    return result.stdout.decode()


def test_a_vehicle_named_by_the_xacro_arg_is_the_file_in_config_vehicle():
    """vehicle:=NAME reads config/vehicle/NAME.yaml; no vehicle: no vehicle link."""
    urdf_file = os.path.join(os.path.abspath(URDF_DIR), "raptor.urdf.xacro")
    by_name = subprocess.run(["xacro", urdf_file, "vehicle:=generic_workclass"],
                             stdout=subprocess.PIPE, check=True).stdout.decode()
    assert by_name == arm_with_vehicle_urdf(None, VEHICLE.path)
    bare = urdf_model.UrdfModel(subprocess.run(["xacro", urdf_file], stdout=subprocess.PIPE,
                                               check=True).stdout.decode())
    assert "vehicle" not in bare.link_elements


def test_the_urdf_vehicle_is_the_vehicle_file_shape_for_shape(tmp_path):
    model = urdf_model.UrdfModel(arm_with_vehicle_urdf(tmp_path, VEHICLE.path))
    assert model.joints["vehicle_mount"].parent == "base_link"
    link = model.link_elements["vehicle"]
    for kind in ("visual", "collision"):
        elements = {e.get("name"): e for e in link.findall(kind)}
        assert sorted(elements) == sorted(s.name for s in VEHICLE.shapes), kind
        for shape in VEHICLE.shapes:
            element = elements[shape.name]
            origin = element.find("origin")
            pose = np.eye(4)
            pose[:3, :3] = transforms.rpy_matrix([float(v) for v in origin.get("rpy").split()])
            pose[:3, 3] = [float(v) for v in origin.get("xyz").split()]
            assert np.allclose(pose, shape.pose), (kind, shape.name)
            geometry = element.find("geometry/" + shape.type)
            if shape.type == "box":
                size = [float(v) for v in geometry.get("size").split()]
            else:
                size = [float(geometry.get("radius")), float(geometry.get("length"))]
            assert size == pytest.approx(list(shape.dimensions)), (kind, shape.name)


def test_the_vehicle_in_the_urdf_is_not_checked_twice(tmp_path):
    model = urdf_model.UrdfModel(arm_with_vehicle_urdf(tmp_path, VEHICLE.path))
    hulls = arm_geometry.link_hulls(model, LIMITS.hull_part_gap_m)
    assert "vehicle" not in hulls          # no mesh: the engine has the file's shapes
    engines = builder.Engines(model, hulls, LIMITS, ALLOWED, VEHICLE)
    assert len(engines.full.pairs) == 74
    assert engines.full.evaluate(scene.pose(**CONTACT_VEHICLE)).pair == (
        "wrist_yaw", "vehicle/porch")


def test_the_poses_of_a_second_source_are_not_checked_and_it_is_said():
    """Issue 20: clearance evaluated a second publisher's poses as the arm's. It follows
    one source (display.one_source); the status is ERROR naming both while two send."""
    wall = [50.0]
    node, published, _, _ = make_node(wall=lambda: wall[0])
    node.on_joint_state(joint_state(1.0))
    assert node.evaluate_pending() is not None
    other = joint_state(1.1, **CONTACT_SELF)
    other._connection_header = {"callerid": "/rostopic_77"}
    node.on_joint_state(other)
    assert node.evaluate_pending() is None            # not taken: nothing to evaluate
    assert published[-1].level == severity.OK         # the contact pose was never checked
    stat = status(node.diagnose)
    assert stat.level == severity.ERROR
    assert ("two sources on raptor: /raptor_serial_node and /rostopic_77; the clearance "
            "follows /raptor_serial_node only") in stat.message


def test_without_coal_the_node_imports_and_names_the_missing_library():
    """coal and hpp-fcl blocked (None in sys.modules, as when neither is installed): the
    node module still imports, and says why there is no engine."""
    code = ("import sys; sys.modules['coal'] = sys.modules['hppfcl'] = None\n"
            "from raptor_viz.nodes import clearance\n"
            "print(clearance.LIBRARY_MISSING)")
    result = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert "raptor_viz.clearance needs the PyPI package coal" in result.stdout


def test_without_coal_main_says_clearance_off_in_one_line_and_stays_down(monkeypatch,
                                                                            capsys):
    """Then main() reports "clearance off: ..." as its Stopped status (reporting.
    stay_down: the watchers name it, the console's badge says CLEARANCE NOT CHECKED with
    the reason) instead of dying, and touches no data file."""
    said = []
    monkeypatch.setattr(clearance, "LIBRARY_MISSING", "raptor_viz.clearance needs the "
                        "PyPI package coal (3.0.3): run `sh tools/ensure-deps`")
    monkeypatch.setattr(clearance.rospy, "init_node", lambda *a, **k: None)
    monkeypatch.setattr(clearance, "watch_master", lambda **k: None)
    monkeypatch.setattr(clearance.reporting, "stay_down", lambda line: said.append(line) or 2)
    monkeypatch.setattr(clearance.rospy, "get_param", lambda *a: pytest.fail("read " + a[0]))
    assert clearance.main() == 2
    assert said == ["clearance off: raptor_viz.clearance needs the PyPI package coal "
                    "(3.0.3): run `sh tools/ensure-deps`"]
    assert capsys.readouterr().err == "raptor_clearance: %s\n" % said[0]

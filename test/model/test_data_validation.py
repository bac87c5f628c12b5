"""Every data file is checked when it is loaded (src/raptor_viz/model/validation.py).

A table of broken files (file x key x bad value -> the one line that names them) goes
through the loader, through the builder that turns the file into what the code uses,
through xacro for the model files (urdf/raptor_data_checks.xacro, the same line), and
through the processes that read each file: each is run on a copy of the package in which
that one file is broken, and must print that one line and exit 2 before doing anything.
The files of config/raptor and of config/vehicle are in the table: one validator for all.
"""
import collections
import copy
import math
import os
import shutil
import subprocess
import sys

import pytest
import yaml

from conftest import MODEL_XACRO, PACKAGE_DIR
from raptor_viz.clearance import allowed, thresholds, vehicle
from raptor_viz.display import liveness
from raptor_viz.link import calibration, health, settings
from raptor_viz.model import data_files, joints, kinematics, urdf_model, validation
from raptor_viz.model.data_errors import EXIT_BAD_DATA, DataFileError
from sweeps import samples

DELETE = object()
Case = collections.namedtuple("Case", "file path value problem")
Case.__doc__ = """file: the broken file of config/raptor or config/vehicle (folder_of);
path: the key path to change; value: its new value (DELETE: the key is removed); problem:
the line after "FILE: "."""

#: The files of config/vehicle: each one vehicle, with the one schema of that folder.
VEHICLE_FILES = sorted(n for n in os.listdir(os.path.dirname(
    data_files.config_path("any.yaml", model="vehicle"))) if n.endswith(".yaml"))


def folder_of(name):
    """The folder of config/ a file of the table is in (its `model`)."""
    return "vehicle" if name in VEHICLE_FILES else "raptor"


LIMIT_KEYS = ", ".join(validation.LIMIT_KEYS)
SERIAL_KEYS = ", ".join(key for key, _ in validation.SERIAL_SETTINGS)

CASES = [
    # serial.yaml: a missing key was a bare KeyError: 'baud'; a negative backoff spun a core.
    Case("serial.yaml", ("serial", "baud"), DELETE, "serial.baud is missing"),
    Case("serial.yaml", ("serial", "baud"), 0, "serial.baud must be positive, not 0 (bit/s)"),
    Case("serial.yaml", ("serial", "port"), "", "serial.port must not be empty"),
    Case("serial.yaml", ("serial", "reopen_backoff_min_s"), -0.05,
         "serial.reopen_backoff_min_s must be positive, not -0.05 (s)"),
    Case("serial.yaml", ("serial", "reopen_backoff_max_s"), 0.01,
         "serial.reopen_backoff_max_s must be at least reopen_backoff_min_s (0.05), not 0.01 (s)"),
    Case("serial.yaml", ("serial", "socket_silence_s"), DELETE,
         "serial.socket_silence_s is missing"),
    Case("serial.yaml", ("serial", "calibration", "elbow_pivot", "offset"), math.nan,
         "serial.calibration.elbow_pivot.offset must be finite, not nan"),
    Case("serial.yaml", ("serial", "calibration", "jaw", "sign"), 0,
         "serial.calibration.jaw.sign must be one of 1, -1, not 0"),
    Case("serial.yaml", ("serial", "bitrate"), 115200,
         "serial.bitrate is not a known key (known: %s)" % SERIAL_KEYS),
    # health.yaml: .nan meant never stale, a negative threshold always stale, a rate of 0
    # a ZeroDivisionError.
    Case("health.yaml", ("health", "stale_periods"), math.nan,
         "health.stale_periods must be finite, not nan"),
    Case("health.yaml", ("health", "stale_min_s"), -0.1,
         "health.stale_min_s must be at least 0, not -0.1 (s)"),
    Case("health.yaml", ("health", "nominal_rate_hz"), 0,
         "health.nominal_rate_hz must be positive, not 0 (Hz)"),
    Case("health.yaml", ("health", "frozen_after_s"), DELETE, "health.frozen_after_s is missing"),
    Case("health.yaml", ("health", "jump_factor"), "2",
         "health.jump_factor must be a number, not '2'"),
    Case("health.yaml", ("health", "stale_periods"), 0.5,
         "health.stale_periods must be at least 1, not 0.5 (frame periods)"),
    # liveness.yaml: a silence shorter than two report periods calls one late report a
    # dead node; markers that live no longer than a period blink between refreshes.
    Case("liveness.yaml", ("liveness", "silent_after_s"), 0.6,
         "liveness.silent_after_s must be at least twice report_period_s (0.5), not 0.6 "
         "(s): one late report would be called silence"),
    Case("liveness.yaml", ("liveness", "marker_lifetime_s"), 0.5,
         "liveness.marker_lifetime_s must be more than report_period_s (0.5), not 0.5 "
         "(s): markers would vanish between two refreshes"),
    Case("liveness.yaml", ("liveness", "report_period_s"), math.inf,
         "liveness.report_period_s must be finite, not inf"),
    Case("liveness.yaml", ("liveness", "tf_lag_s"), DELETE, "liveness.tf_lag_s is missing"),
    Case("sensors.yaml", ("sensors", "elbow_pivot", "at_rest"), "sleeps",
         "sensors.elbow_pivot.at_rest must be one of dithers, holds, not 'sleeps'"),
    Case("sensors.yaml", ("sensors", "jaw", "lsb"), -1e-5,
         "sensors.jaw.lsb must be positive, not -1e-05 (m)"),
    Case("sensors.yaml", ("sensors", "jaw"), DELETE, "sensors.jaw is missing"),
    # joint_limits.yaml: lower > upper passed xacro and check_urdf and flagged the joint
    # forever.
    Case("joint_limits.yaml", ("joint_limits", "elbow_pivot", "min_position"), 2.5,
         "joint_limits.elbow_pivot.min_position must be below max_position "
         "(2.0943951023931953), not 2.5"),
    Case("joint_limits.yaml", ("joint_limits", "wrist_yaw", "max_velocity"), math.inf,
         "joint_limits.wrist_yaw.max_velocity must be finite, not inf"),
    Case("joint_limits.yaml", ("joint_limits", "wrist_pitch", "max_effort"), -430.0,
         "joint_limits.wrist_pitch.max_effort must be positive, not -430.0 (N m)"),
    Case("joint_limits.yaml", ("joint_limits", "jaw", "max_effort"), DELETE,
         "joint_limits.jaw.max_effort is missing"),
    Case("joint_limits.yaml", ("joint_limits", "shoulder_azimuth", "has_position_limits"), "yes",
         "joint_limits.shoulder_azimuth.has_position_limits must be true or false, not 'yes'"),
    Case("joint_limits.yaml", ("joint_limits", "jaw", "has_position_limits"), False,
         "joint_limits.jaw.has_position_limits must be true for a prismatic joint: only a "
         "revolute joint can turn without limits"),
    Case("joint_limits.yaml", ("joint_limits", "wrist_rotate", "has_position_limits"), False,
         "joint_limits.wrist_rotate.min_position must not be given while has_position_limits "
         "is false"),
    Case("joint_limits.yaml", ("joint_limits", "elbow_pivot", "has_velocity_limits"), False,
         "joint_limits.elbow_pivot.has_velocity_limits must be true: a URDF joint needs "
         "max_velocity, and the health checks' jump test uses it"),
    Case("joint_limits.yaml", ("joint_limits", "shoulder_azimuth", "lower_deg"), -135.0,
         "joint_limits.shoulder_azimuth.lower_deg is not a known key (known: %s)" % LIMIT_KEYS),
    Case("joint_limits.yaml", ("joint_limits", "joint0"), {"has_position_limits": True},
         "joint_limits.joint0 is not a joint of joints.yaml"),
    # kinematics.yaml: NaN gave raptor_fk a NaN matrix and exit 0.
    Case("kinematics.yaml", ("tool_length_mm",), math.nan,
         "tool_length_mm must be finite, not nan"),
    Case("kinematics.yaml", ("joint_offsets_mm", "elbow_pivot", 1), math.nan,
         "joint_offsets_mm.elbow_pivot[1] must be finite, not nan"),
    Case("kinematics.yaml", ("joint_offsets_mm", "wrist_pitch"), [139.96, -375.69],
         "joint_offsets_mm.wrist_pitch must be a list of 3 numbers, not [139.96, -375.69]"),
    Case("kinematics.yaml", ("joint_offsets_mm", "wrist_yaw"), DELETE,
         "joint_offsets_mm.wrist_yaw is missing"),
    Case("kinematics.yaml", ("cad_frame", "unit_m"), 0,
         "cad_frame.unit_m must be positive, not 0 (m)"),
    Case("kinematics.yaml", ("cad_frame", "to_urdf", 1, 1), 1.0,
         "cad_frame.to_urdf must be a rotation matrix (orthonormal rows, determinant +1), "
         "not [[1.0, 0.0, 0.0], [0.0, 1.0, -1.0], [0.0, 1.0, 0.0]]"),
    Case("collision.yaml", ("collision", "forearm", "radius_mm"), -69.0,
         "collision.forearm.radius_mm must be positive, not -69.0 (mm)"),
    Case("collision.yaml", ("collision", "gripper", "p1_mm"), [298.52, 200.75, 2.26],
         "collision.gripper.p1_mm must differ from p0_mm: a cylinder needs an axis"),
    Case("collision.yaml", ("collision", "azimuth", "p0_mm", 2), "0",
         "collision.azimuth.p0_mm[2] must be a number, not '0'"),
    Case("joints.yaml", ("joints", 2, "type"), "continuous",
         "joints[2].type must be one of revolute, prismatic, not 'continuous'"),
    Case("joints.yaml", ("joints", 6, "display_unit"), "deg",
         "joints[6].display_unit must be one of mm, m for a prismatic joint, not 'deg'"),
    Case("joints.yaml", ("joints", 1, "name"), "shoulder_azimuth",
         "joints[1].name must differ from joints[0].name, not 'shoulder_azimuth'"),
    # clearance.yaml, allowed_collisions.yaml and the vehicle files had a validator of
    # their own (raptor_viz.clearance.data) with other wording; now they are SCHEMAS'.
    Case("clearance.yaml", ("clearance", "rate_hz"), 0,
         "clearance.rate_hz must be positive, not 0 (Hz)"),
    Case("clearance.yaml", ("clearance", "contact_distance_m"), DELETE,
         "clearance.contact_distance_m is missing"),
    Case("clearance.yaml", ("clearance", "never_margin_m"), 0.05,
         "clearance.never_margin_m must be at least the warning distances (0.1): a pair "
         "left out of the checks must never come close enough to warn, not 0.05"),
    Case("allowed_collisions.yaml", ("allowed_collisions", "samples"), 2.5,
         "allowed_collisions.samples must be a whole number, not 2.5"),
    Case("allowed_collisions.yaml", ("allowed_collisions", "pairs", 3, "reason"), "sometimes",
         "allowed_collisions.pairs[3].reason must be one of adjacent, always, never, not "
         "'sometimes'"),
    Case("allowed_collisions.yaml", ("allowed_collisions", "pairs", 0, "min_distance_m"), 0.3,
         "allowed_collisions.pairs[0].min_distance_m is not a known key (known: reason, a, b)"),
    Case("allowed_collisions.yaml", ("allowed_collisions", "pairs", 2, "min_distance_m"), 0.15,
         "allowed_collisions.pairs[2].min_distance_m is 0.15, not above never_margin_m (0.2): "
         "the pair must be checked"),
    Case("allowed_collisions.yaml", ("allowed_collisions", "pairs", 1),
         {"a": "azimuth", "b": "base_link", "reason": "adjacent"},
         "allowed_collisions.pairs[1] names the pair azimuth, base_link of pairs[0] again"),
    Case("allowed_collisions.yaml", ("allowed_collisions", "checked", 0, "min_distance_m"),
         math.nan, "allowed_collisions.checked[0].min_distance_m must be finite, not nan"),
    Case("camera_alignment.yaml", ("camera_alignment", "min_views"), 3,
         "camera_alignment.min_views must be at least 4, not 3"),
    Case("camera_alignment.yaml", ("camera_alignment", "min_views"), 6.5,
         "camera_alignment.min_views must be a whole number, not 6.5"),
    Case("camera_alignment.yaml", ("camera_alignment", "min_distinct_mm"), 0,
         "camera_alignment.min_distinct_mm must be positive, not 0 (mm)"),
    Case("camera_alignment.yaml", ("camera_alignment", "max_uncertainty_deg"), DELETE,
         "camera_alignment.max_uncertainty_deg is missing"),
    Case("camera_alignment.yaml", ("camera_alignment", "min_spread_ratio"), math.inf,
         "camera_alignment.min_spread_ratio must be finite, not inf"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "skid", "type"), "sphere",
         "vehicle.shapes.skid.type must be one of box, cylinder, not 'sphere'"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "porch", "size", 2), 0,
         "vehicle.shapes.porch.size[2] must be positive, not 0 (m)"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "pilot_camera", "rpy"), [0.0, 1.5708],
         "vehicle.shapes.pilot_camera.rpy must be a list of 3 numbers, not [0.0, 1.5708]"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "pilot_camera", "source"), DELETE,
         "vehicle.shapes.pilot_camera.source is missing"),
    Case("generic_workclass.yaml", ("vehicle", "frame"), "rov_frame",
         "vehicle.frame must be base_link (the arm's mount frame, in which the shapes are "
         "given), not 'rov_frame'"),
    # xacro read the vehicle file unchecked: a missing key was "The yaml dictionary has no
    # key 'xyz'", with no file named (issue 20). Every vehicle case also goes through xacro.
    Case("generic_workclass.yaml", ("vehicle", "shapes", "porch", "xyz"), DELETE,
         "vehicle.shapes.porch.xyz is missing"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "porch", "colour"), "grey",
         "vehicle.shapes.porch.colour is not a known key (known: type, size, xyz, rpy, source)"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "light_port", "size"), [0.1, 0.1, 0.1],
         "vehicle.shapes.light_port.size is not a known key (known: type, radius, length, xyz, "
         "rpy, source)"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "light_port", "radius"), math.nan,
         "vehicle.shapes.light_port.radius must be finite, not nan"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "tool tray"),
         {"type": "box", "size": [0.3, 0.3, 0.1], "xyz": [0.0, 0.5, -0.2],
          "rpy": [0.0, 0.0, 0.0], "source": "measured"},
         "vehicle.shapes.tool tray is not a name of letters, digits and _"),
    Case("generic_workclass.yaml", ("vehicle", "shapes"), {}, "vehicle.shapes must not be empty"),
    Case("generic_workclass.yaml", ("vehicle", "name"), 7, "vehicle.name must be a text, not 7"),
    # The bounds (validation.VEHICLE_EXTENT_M, VEHICLE_ANGLE_RAD): a shape at 1e300 m or
    # of 1e6 m put a false contact on screen.
    Case("generic_workclass.yaml", ("vehicle", "shapes", "frame", "xyz", 0), 1e300,
         "vehicle.shapes.frame.xyz[0] must be at most 20, not 1e+300 (m)"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "skid", "size", 1), 25.0,
         "vehicle.shapes.skid.size[1] must be at most 20, not 25.0 (m)"),
    Case("generic_workclass.yaml", ("vehicle", "shapes", "pilot_camera", "rpy", 1), -7.0,
         "vehicle.shapes.pilot_camera.rpy[1] must be at least -6.28319, not -7.0 (rad)"),
    Case("generic_workclass.yaml", ("vehicle", "altimeter", "offset_m"), -30.0,
         "vehicle.altimeter.offset_m must be at least -20, not -30.0 (m)"),
    Case("generic_workclass.yaml", ("vehicle", "altimeter", "offset_m"), DELETE,
         "vehicle.altimeter.offset_m is missing"),
    # the frame its ranges must carry (raptor_clearance refuses others), optional
    Case("generic_workclass.yaml", ("vehicle", "altimeter", "frame_id"), " ",
         "vehicle.altimeter.frame_id must not be empty"),
    Case("generic_workclass.yaml", ("vehicle", "altimeter", "range_m"), 3.0,
         "vehicle.altimeter.range_m is not a known key (known: offset_m, source, frame_id)"),
]

#: The processes that read each file, and how to start them (after the script's path).
PROCESSES = {
    "raptor_fk": ["0", "0", "0", "0", "0", "0"],
    "raptor_emulator": ["--duration", "0.5", "--link", "{tmp}/emulator-link"],
    "raptor_serial_node": [],
    "raptor_calibrate": ["--config", "{package}/config/raptor/serial.yaml"],
}
READERS = {
    "joints.yaml": ["raptor_fk", "raptor_emulator"],
    "joint_limits.yaml": ["raptor_fk", "raptor_emulator"],
    "kinematics.yaml": ["raptor_fk"],
    "collision.yaml": [],
    "serial.yaml": ["raptor_serial_node", "raptor_calibrate"],
    "health.yaml": ["raptor_serial_node"],
    # every node reads it after rospy.init_node (nodes.reporting): liveness.load is the
    # loader checked here.
    "liveness.yaml": [],
    "sensors.yaml": ["raptor_serial_node"],
    # raptor_clearance reads these after rospy.init_node, so it needs a master: its
    # one line is checked by test/nodes/test_clearance_node.py, not here.
    "clearance.yaml": [],
    "allowed_collisions.yaml": [],
    # raptor_align_camera reads it only after its views and calibration files, which
    # this table does not make: alignment.load_thresholds is the loader checked here.
    "camera_alignment.yaml": [],
}
READERS.update((name, []) for name in VEHICLE_FILES)
#: The model files and the xacro argument that gives each.
XACRO_ARGS = {"kinematics.yaml": "kinematics_file", "joint_limits.yaml": "limits_file",
              "collision.yaml": "collision_file"}
#: ... and the vehicle files (urdf/vehicle.xacro, checked by raptor_data_checks.xacro).
XACRO_ARGS.update((name, "vehicle") for name in VEHICLE_FILES)
PROCESS_TIMEOUT_S = 30


def case_id(case):
    value = "deleted" if case.value is DELETE else repr(case.value)
    return "%s:%s=%s" % (case.file, ".".join(str(p) for p in case.path), value[:20])


def broken(case):
    """The package's file (parsed, not checked) with the case's one change."""
    document = copy.deepcopy(data_files.read_yaml(
        data_files.config_path(case.file, folder_of(case.file))))
    parent = document
    for part in case.path[:-1]:
        parent = parent[part]
    if case.value is DELETE:
        del parent[case.path[-1]]
    else:
        parent[case.path[-1]] = copy.deepcopy(case.value)
    return document


def write(document, path):
    with open(path, "w", encoding="utf-8") as stream:
        yaml.safe_dump(document, stream, sort_keys=False)


def build(name, path):
    """What the code makes of the file at `path`: the consumer's own object."""
    where = str(path)
    if name in ("joints.yaml", "joint_limits.yaml"):
        documents = {n: data_files.read_yaml(data_files.config_path(n))
                     for n in ("joints.yaml", "joint_limits.yaml")}
        documents[name] = data_files.read_yaml(path)
        return joints.from_documents(documents["joints.yaml"], documents["joint_limits.yaml"],
                                     **{"joints_file" if name == "joints.yaml"
                                        else "limits_file": where})
    if name == "kinematics.yaml":
        return kinematics.dh_table_from_geometry(data_files.read_yaml(path), where)
    if name == "serial.yaml":
        return settings.load(path=path)
    if name == "health.yaml":
        return health.thresholds_from_yaml(data_files.read_yaml(path), where)
    if name == "liveness.yaml":
        return liveness.load(path)
    if name == "sensors.yaml":
        return health.sensors_from_yaml(data_files.read_yaml(path), joints.load(), where)
    if name == "clearance.yaml":
        return thresholds.load(path)
    if name == "allowed_collisions.yaml":
        return allowed.load(path)
    if name in VEHICLE_FILES:
        return vehicle.load(path)
    return data_files.load_yaml(name, path=path)


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    """A copy of the package's Python code, package.xml and generated messages, with its
    own config/ (restored for each case): its processes find their data there."""
    root = tmp_path_factory.mktemp("package")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copy(os.path.join(PACKAGE_DIR, "package.xml"), str(root))
    shutil.copytree(os.path.join(PACKAGE_DIR, "src", "raptor_viz"),
                    str(root / "src" / "raptor_viz"), ignore=ignore)
    import raptor_viz.msg   # the catkin workspace's generated messages (ArmHealth)
    shutil.copytree(os.path.dirname(raptor_viz.msg.__file__),
                    str(root / "src" / "raptor_viz" / "msg"), ignore=ignore)
    return root


@pytest.fixture
def broken_package(package, tmp_path):
    config = package / "config"
    if config.exists():
        shutil.rmtree(str(config))
    shutil.copytree(os.path.join(PACKAGE_DIR, "config"), str(config))
    return package


def run_process(name, package, tmp):
    args = [arg.format(tmp=tmp, package=package) for arg in PROCESSES[name]]
    paths = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(package / "src")] + paths),
               # no master: must not get that far
               ROS_HOME=str(tmp), ROS_MASTER_URI="http://127.0.0.1:9/")
    return subprocess.run([sys.executable, os.path.join(PACKAGE_DIR, "scripts", name)] + args,
                          stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, env=env, timeout=PROCESS_TIMEOUT_S)


def run_xacro(**args):
    return subprocess.run(["xacro", MODEL_XACRO]
                          + ["%s:=%s" % item for item in sorted(args.items())],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=False)


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_a_broken_file_is_one_line_naming_file_and_key_everywhere_it_is_read(
        case, broken_package, tmp_path):
    folder = folder_of(case.file)
    path = broken_package / "config" / folder / case.file
    write(broken(case), str(path))
    expected = "%s: %s" % (path, case.problem)

    with pytest.raises(DataFileError) as loaded:
        data_files.load_yaml(case.file, model=folder, path=str(path))
    assert str(loaded.value) == expected
    with pytest.raises(DataFileError) as built:
        build(case.file, str(path))
    assert str(built.value) == expected

    if case.file in XACRO_ARGS:
        result = run_xacro(**{XACRO_ARGS[case.file]: str(path)})
        assert (result.returncode, result.stdout) == (2, ""), result.stderr
        assert result.stderr.splitlines()[0].strip() == "error: " + expected

    for name in READERS[case.file]:
        result = run_process(name, broken_package, tmp_path)
        line = "%s: config/%s/%s: %s" % (name, folder, case.file, case.problem)
        assert (result.returncode, result.stdout, result.stderr) == (EXIT_BAD_DATA, "", line + "\n")


def test_the_packages_files_all_have_a_schema_and_follow_it():
    folder = os.path.dirname(data_files.config_path("joints.yaml"))
    names = sorted(n for n in os.listdir(folder) if n.endswith(".yaml"))
    assert names == sorted(validation.SCHEMAS)
    for name in names:
        data_files.load_yaml(name)
    assert VEHICLE_FILES and list(validation.FOLDER_SCHEMAS) == ["vehicle"]
    for name in VEHICLE_FILES:
        data_files.load_yaml(name, model="vehicle")


def test_a_file_with_no_schema_is_refused_before_it_is_read(tmp_path):
    with pytest.raises(ValueError, match=r"no schema for a data file named 'clearence.yaml' "
                                         r"in config/raptor"):
        data_files.load_yaml("clearence.yaml", path=str(tmp_path / "nowhere.yaml"))


def test_the_table_has_a_case_for_every_file_and_each_kind_of_fault():
    assert {case.file for case in CASES} == set(validation.SCHEMAS) | set(VEHICLE_FILES)
    kinds = {"is missing", "must be a number", "must be finite, not nan", "not inf",
             "must be positive", "must be at least", "must be at most",
             "must be below max_position",
             "is not a known key", "must be true or false", "must be one of"}
    assert all(any(kind in case.problem for case in CASES) for kind in kinds)


def test_unreadable_and_non_yaml_files_are_one_line_too(tmp_path):
    missing = tmp_path / "health.yaml"
    with pytest.raises(DataFileError, match=r"^%s: cannot be read: No such file" % missing):
        data_files.load_yaml("health.yaml", path=str(missing))
    missing.write_text("health: {stale_periods: [3\n")
    with pytest.raises(DataFileError) as error:
        data_files.load_yaml("health.yaml", path=str(missing))
    assert str(error.value).startswith("%s: is not valid YAML: " % missing)
    assert "\n" not in str(error.value)
    missing.write_text("")
    with pytest.raises(DataFileError, match=r": must be a mapping of keys, not None$"):
        data_files.load_yaml("health.yaml", path=str(missing))


def test_the_package_files_are_named_relative_to_the_package():
    document = data_files.read_yaml(data_files.config_path("health.yaml"))
    document["health"]["stale_periods"] = math.nan
    with pytest.raises(DataFileError) as error:
        health.thresholds_from_yaml(document)
    assert str(error.value) == ("config/raptor/health.yaml: health.stale_periods must be "
                                "finite, not nan")


def test_a_bad_ros_parameter_is_named_like_a_key():
    with pytest.raises(DataFileError) as error:
        settings.load({"baud": "abc"})
    assert str(error.value) == "ROS parameters: ~baud must be a number, not 'abc'"
    with pytest.raises(DataFileError, match=r"with ROS parameters ~reopen_backoff_max_s: "
                                            r"serial.reopen_backoff_max_s must be at least"):
        settings.load({"reopen_backoff_max_s": 0.001})
    assert settings.load({"baud": 115200})["baud"] == 115200


def test_the_old_error_names_are_the_one_error_type():
    assert joints.RegistryError is DataFileError and health.ConfigError is DataFileError
    assert issubclass(calibration.ConfigError, DataFileError)


def test_the_d_h_models_own_needs_are_named_with_their_key():
    geometry = data_files.read_yaml(data_files.config_path("kinematics.yaml"))
    geometry["joint_offsets_mm"]["elbow_pivot"][2] = 1.0
    with pytest.raises(DataFileError) as error:
        kinematics.dh_table_from_geometry(geometry)
    assert str(error.value) == (
        "config/raptor/kinematics.yaml: joint_offsets_mm.elbow_pivot must lie in the arm's "
        "plane (no lateral offset) for the D-H model, not [5.6, 662.93, 1.0]")


@pytest.mark.parametrize("text", ["0 0", "0 0 abc", "0 0 nan"])
def test_xacro_refuses_a_mesh_rpy_that_is_not_three_numbers(text):
    result = run_xacro(mesh_rpy=text)
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.splitlines()[0].strip() == (
        "error: mesh_rpy must be three numbers, roll pitch yaw in radians (e.g. "
        "'0 0 -1.5707963267948966'), not %r" % text)


def many_shapes(count):
    """A vehicle file of `count` shapes, boxes and cylinders in turn, each in its own place."""
    shapes = collections.OrderedDict()
    for index in range(count):
        place = {"xyz": [-1.5 - 0.001 * index, 0.5, 0.2], "rpy": [0.0, 0.1, 0.0],
                 "source": "test"}
        if index % 2:
            shapes["s%04d" % index] = dict(type="box", size=[0.1, 0.2, 0.3], **place)
        else:
            shapes["s%04d" % index] = dict(type="cylinder", radius=0.05, length=0.2, **place)
    return {"vehicle": {"name": "many shapes", "frame": "base_link", "shapes": dict(shapes)}}


@pytest.mark.parametrize("count", samples([300], [300, 1000]))
def test_a_vehicle_of_many_shapes_builds_every_shape_in_order(count, tmp_path):
    """urdf/vehicle.xacro recursed once per shape, and xacro stopped at about 250 shapes
    ("maximum recursion depth exceeded"); it now halves the shapes (log2(n) deep), and the
    check is one expression. 300 shapes are past where it stopped (1.5 s here, 2 shared
    cores); make test-long also builds 1,000 (3.6 s)."""
    path = tmp_path / "many.yaml"
    write(many_shapes(count), str(path))
    assert len(vehicle.load(str(path)).shapes) == count
    result = run_xacro(vehicle=str(path))
    assert result.returncode == 0, result.stderr[-2000:]
    link = urdf_model.UrdfModel(result.stdout).link_elements["vehicle"]
    names = ["s%04d" % index for index in range(count)]
    # each shape's visual then its collision, in the file's order, as before
    assert [(e.tag, e.get("name")) for e in link] == [
        (kind, name) for name in names for kind in ("visual", "collision")]
    for kind in ("visual", "collision"):
        elements = link.findall(kind)
        assert [e.get("name") for e in elements] == names, kind
        assert [float(e.find("origin").get("xyz").split()[0]) for e in elements] == [
            -1.5 - 0.001 * index for index in range(count)]
        assert [e.find("geometry")[0].tag for e in elements] == [
            "box" if index % 2 else "cylinder" for index in range(count)]


def test_the_last_of_1000_shapes_is_checked_and_named(tmp_path):
    document = many_shapes(1000)
    document["vehicle"]["shapes"]["s0999"]["size"][2] = -0.3
    path = tmp_path / "many.yaml"
    write(document, str(path))
    expected = "%s: vehicle.shapes.s0999.size[2] must be positive, not -0.3 (m)" % path
    with pytest.raises(DataFileError) as error:
        vehicle.load(str(path))
    assert str(error.value) == expected
    result = run_xacro(vehicle=str(path))
    assert (result.returncode, result.stdout) == (2, "")
    assert result.stderr.splitlines()[0].strip() == "error: " + expected

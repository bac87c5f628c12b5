"""raptor_check_launch, the check display.launch and replay.launch run before anything
starts: each bad argument is one line naming it (test/package/test_launch.py runs it
through roslaunch)."""
import os
import xml.etree.ElementTree as ElementTree

import pytest

from raptor_viz.cli import check_launch_args as checker
from raptor_viz.model import data_files

RVIZ = os.path.join(data_files.package_dir(), "rviz", "raptor.rviz")
GOOD = {"source": "emulator", "port": "", "baud": "", "rate": "100", "motion": "chapter6",
        "faults": "", "mesh_dir": "package://raptor_viz/meshes/visual", "mesh_rpy": "",
        "rviz_config": RVIZ,
        "camera_rate": "15", "tracer_window": "10", "joint_state_rate": "200",
        "camera": "false", "rviz": "true", "console": "False", "tracer": "1", "ghost": "0",
        "use_joint_state_publisher": "false"}


def pairs(**changes):
    values = dict(GOOD, **changes)
    return ["%s=%s" % item for item in values.items()]


def test_display_launch_s_defaults_pass():
    checker.check("display.launch", pairs())


@pytest.mark.parametrize("offset", ["", "-1.0", "20", "-20.0"])
def test_an_altimeter_offset_within_the_vehicle_s_bound_passes(offset):
    checker.check("display.launch", pairs(altimeter_offset_m=offset))


def test_the_thesis_s_mesh_rotation_passes():
    checker.check("display.launch", pairs(mesh_rpy="0 0 -1.5707963267948966"))


@pytest.mark.parametrize("changes, message", [
    ({"source": "Serial"}, "source:=Serial: must be one of emulator, serial, sim, gui"),
    ({"source": "serial", "baud": "9600.5"}, "baud:=9600.5: '9600.5' is not a whole number"),
    ({"source": "serial", "baud": "-9600"}, "baud:=-9600: must be a whole number > 0"),
    ({"rate": ""}, "rate:=: '' is not a number"),
    ({"rate": "inf"}, "rate:=inf: 'inf' is not a number"),
    ({"motion": "sweep:knee"}, "motion:=sweep:knee: unknown motion"),
    ({"faults": "jump@3+1:elbow_pivot drop@x"},
     "faults:=jump@3+1:elbow_pivot drop@x: bad fault 'drop@x'"),
    ({"source": "sim", "faults": "drop@1+1"},
     "faults:=drop@1+1: only source:=emulator uses it (source:=sim)"),
    ({"source": "gui", "port": "/dev/ttyUSB0"}, "port:=/dev/ttyUSB0: only source:=serial uses it"),
    ({"baud": "115200"}, "baud:=115200: only source:=serial uses it (source:=emulator)"),
    ({"mesh_dir": "http://example.com/meshes"}, "not a package:// or file:// URL"),
    ({"mesh_dir": "file://host/meshes"}, "a file:// URL on another host (host)"),
    ({"mesh_dir": ""}, "mesh_dir:=: empty"),
    ({"rviz_config": "/"}, "rviz_config:=/: /: is a directory"),
    ({"camera": "yes"}, "camera:=yes: must be true or false"),
    ({"joint_state_rate": "0"}, "joint_state_rate:=0: must be a number > 0"),
    ({"mesh_rpy": "0 0"}, "mesh_rpy:=0 0: must be three numbers, roll pitch yaw in rad"),
    ({"mesh_rpy": "0 0 pi"}, "mesh_rpy:=0 0 pi: 'pi' is not a number"),
    # raptor_clearance refuses what the vehicle file's altimeter.offset_m may not be
    ({"altimeter_offset_m": "1e300"}, "altimeter_offset_m:=1e300: must be within 20 m of "
                                      "base_link, as a vehicle file's altimeter.offset_m, "
                                      "not '1e300'"),
    ({"altimeter_offset_m": "nan"}, "altimeter_offset_m:=nan: 'nan' is not a number"),
])
def test_a_bad_value_is_named_with_what_is_wrong(changes, message):
    with pytest.raises(checker.BadArgument) as error:
        checker.check("display.launch", pairs(**changes))
    assert message in str(error.value)
    assert "\n" not in str(error.value)


def test_the_mesh_names_are_those_of_the_urdf(urdf_xml):
    """The check reads the names from the macro; xacro's output names the same files."""
    in_urdf = {mesh.get("filename") for mesh in ElementTree.fromstring(urdf_xml).iter("mesh")}
    assert len(in_urdf) >= 9
    assert {"package://raptor_viz/meshes/visual/" + name
            for name in checker.mesh_names()} == in_urdf


def test_missing_meshes_are_named(tmp_path):
    (tmp_path / "base.stl").write_bytes(b"solid\n")
    with pytest.raises(checker.BadArgument) as error:
        checker.check("display.launch", pairs(mesh_dir="file://%s" % tmp_path))
    message = str(error.value)
    assert "8 of the URDF's mesh files missing or unreadable in %s" % tmp_path in message
    assert "link-2.stl" in message and "base.stl" not in message


def test_a_user_s_complete_mesh_folder_passes(tmp_path):
    meshes = os.path.join(data_files.package_dir(), "meshes", "visual")
    for name in os.listdir(meshes):
        os.symlink(os.path.join(meshes, name), tmp_path / name)
    checker.check("display.launch", pairs(mesh_dir="file://%s" % tmp_path))


def test_an_argument_without_a_check_is_refused():
    """A launch file that passes an argument the checker does not know has a check
    missing: refused, not waved through."""
    with pytest.raises(checker.BadArgument, match="record_raw=x"):
        checker.check("display.launch", pairs() + ["record_raw=x"])
    with pytest.raises(checker.BadArgument, match="'rate'"):
        checker.check("display.launch", ["rate"])


def test_the_command_prints_one_line_and_exits_2(capsys):
    assert checker.main(["replay.launch", "bag=/nowhere.bag", "rate=1"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == "replay.launch: bag:=/nowhere.bag: /nowhere.bag: no such file\n"
    assert checker.main(["display.launch"] + pairs()) == 0
    assert capsys.readouterr() == ("", "")


# -- the camera's mount and calibration (docs/camera.md) -------------------------------------

CAMERA_DIR = os.path.join(data_files.package_dir(), "config", "camera")
CALIBRATION = os.path.join(CAMERA_DIR, "synthetic_camera_calibration.yaml")


@pytest.mark.parametrize("changes", [
    {"camera_mount": ""}, {"camera_mount": "none"}, {"camera_mount": "pilot_camera"},
    {"camera_mount": os.path.join(CAMERA_DIR, "pilot_camera.yaml")},
    {"camera": "true", "camera_info_url": ""},
    {"camera": "true", "camera_info_url": CALIBRATION},
    {"camera": "true", "camera_info_url": "file://" + CALIBRATION},
])
def test_good_camera_arguments_pass(changes):
    checker.check("display.launch", pairs(**changes))


def test_bad_camera_arguments_are_one_line(tmp_path):
    bad_mount = tmp_path / "mount.yaml"
    bad_mount.write_text("camera: {parent: vehicle, xyz: [0, 0], rpy: [0, 0, 0], source: x}\n")
    far_mount = tmp_path / "far.yaml"      # issue 20: an angle of 1e300 rad was taken
    far_mount.write_text("camera: {parent: vehicle, xyz: [0, 0, 1], rpy: [0, 1.0e+300, 0], "
                         "source: x}\n")
    bad_calibration = tmp_path / "ost.yaml"
    bad_calibration.write_text(open(CALIBRATION).read().replace("image_width: 320",
                                                                "image_width: -320"))
    cases = [
        ({"camera_mount": "bow_camera"}, "camera_mount:=bow_camera: config/camera/bow_camera.yaml: "
                                         "no such camera mount (there: pilot_camera)"),
        ({"camera_mount": "mounts/bow.yaml"}, "camera_mount:=mounts/bow.yaml: must be a name in "
                                              "config/camera/ or an absolute path"),
        ({"camera_mount": str(bad_mount)}, "camera_mount:=%s: %s: camera.xyz must be a list of 3 "
                                           "numbers, not [0, 0]" % (bad_mount, bad_mount)),
        ({"camera_mount": str(far_mount)}, "camera_mount:=%s: %s: camera.rpy[1] must be at most "
                                           "6.28319, not 1e+300 (rad)" % (far_mount, far_mount)),
        ({"camera": "true", "camera_info_url": str(tmp_path / "none.yaml")},
         "camera_info_url:=%s: %s: no such file" % (tmp_path / "none.yaml",
                                                     tmp_path / "none.yaml")),
        ({"camera": "true", "camera_info_url": str(bad_calibration)},
         "%s: image_width must be positive, not -320 (pixels)" % bad_calibration),
        ({"camera": "true", "camera_info_url": "package://raptor_viz/ost.yaml"},
         "package://raptor_viz/ost.yaml: is no file:// URL or path"),
        ({"camera": "true", "camera_info_url": "ost.yaml"}, "camera_info_url:=ost.yaml: must be a "
                                                            "file:// URL or an absolute path"),
        ({"camera_info_url": CALIBRATION}, "camera_info_url:=%s: only camera:=true uses it "
                                           "(camera:=false)" % CALIBRATION),
    ]
    for changes, message in cases:
        with pytest.raises(checker.BadArgument) as error:
            checker.check("display.launch", pairs(**changes))
        assert message in str(error.value), (changes, str(error.value))
        assert "\n" not in str(error.value)


def test_a_bad_vehicle_file_stops_the_launch_with_its_own_line(tmp_path):
    """The vehicle file's contents are checked before anything starts (issue 20: a bad
    one stopped raptor_clearance alone, and the display ran on without the check)."""
    good = os.path.join(data_files.package_dir(), "config", "vehicle", "generic_workclass.yaml")
    checker.check("display.launch", pairs(vehicle=good))
    checker.check("display.launch", pairs(vehicle="generic_workclass"))
    bad = tmp_path / "vehicle.yaml"
    bad.write_text(open(good).read().replace("size: [2.50, 1.70, 1.70]",
                                             "size: [2.50, .nan, 1.70]"))
    with pytest.raises(checker.BadArgument) as error:
        checker.check("display.launch", pairs(vehicle=str(bad)))
    assert "vehicle:=%s: %s: vehicle.shapes.frame.size[1] must be finite" % (bad, bad) \
        in str(error.value)
    assert "\n" not in str(error.value)


@pytest.mark.parametrize("name, old, new, message", [
    ("serial.yaml", "baud: 1000000", "baud: fast", "config/raptor/serial.yaml: serial.baud"),
    ("health.yaml", "flag_hold_s:", "flag_hold:", "config/raptor/health.yaml: health.flag_hold"),
])
def test_a_bad_data_file_stops_the_launch_before_any_node(tmp_path, monkeypatch, name, old,
                                                          new, message):
    """Issue 20: a bad serial.yaml made raptor_serial_node exit and respawn every 1.5 s
    for as long as the launch ran, with the rest of the display up."""
    real = data_files.config_path
    original = open(real(name)).read()
    assert old in original
    broken = tmp_path / name
    broken.write_text(original.replace(old, new, 1))
    monkeypatch.setattr(data_files, "config_path", lambda n, model="raptor": str(broken)
                        if (n, model) == (name, "raptor") else real(n, model))
    monkeypatch.setattr(data_files, "shown_path", lambda path: "config/raptor/" + name
                        if path == str(broken) else path)
    with pytest.raises(checker.BadArgument) as error:
        checker.check("display.launch", pairs())
    assert str(error.value).startswith(message), str(error.value)
    assert "\n" not in str(error.value)

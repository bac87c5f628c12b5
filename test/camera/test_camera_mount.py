"""The camera's place: the mount file, its frames in the URDF (REP-103 optical), the
default taken from rviz's Operator view, and the same one line from Python and xacro
for a bad file."""
import math
import os
import subprocess
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest
import yaml

from raptor_viz.camera import mount
from raptor_viz.model.data_errors import DataFileError
from raptor_viz.model.transforms import rpy_matrix

from conftest import MODEL_XACRO, PACKAGE_DIR, expand_xacro

RVIZ = os.path.join(PACKAGE_DIR, "rviz", "raptor.rviz")


def joint(urdf, name):
    for element in ElementTree.fromstring(urdf).iter("joint"):
        if element.get("name") == name:
            origin = element.find("origin")
            return (element.find("parent").get("link"), element.find("child").get("link"),
                    [float(v) for v in origin.get("xyz").split()],
                    [float(v) for v in origin.get("rpy").split()])
    raise AssertionError("no joint %s" % name)


def operator_view():
    views = yaml.safe_load(open(RVIZ, encoding="utf-8"))["Visualization Manager"]["Views"]
    return next(v for v in views["Saved"] if v["Name"] == "Operator (ROV camera)")


def test_the_default_mount_is_the_place_of_rviz_s_operator_view():
    """rviz's Orbit view puts its eye at focal + distance (cos yaw cos pitch, sin yaw cos
    pitch, sin pitch) and looks at the focal point (rviz OrbitViewController)."""
    view = operator_view()
    assert view["Class"] == "rviz/Orbit" and view["Target Frame"] == "base_link"
    focal = np.array([view["Focal Point"][k] for k in "XYZ"], float)
    yaw, pitch, distance = view["Yaw"], view["Pitch"], view["Distance"]
    eye = focal + distance * np.array([math.cos(yaw) * math.cos(pitch),
                                       math.sin(yaw) * math.cos(pitch), math.sin(pitch)])
    pilot = mount.read("pilot_camera")
    assert np.allclose(pilot.xyz, eye, atol=0.0005)                   # the file gives mm
    forward = rpy_matrix(pilot.rpy)[:, 0]                              # camera_link's x
    towards_focal = (focal - eye) / np.linalg.norm(focal - eye)
    assert np.degrees(math.acos(min(1.0, forward.dot(towards_focal)))) < 0.01
    assert pilot.parent == mount.VEHICLE


def test_the_optical_frame_is_rep_103_optical():
    """z forward (camera_link's x), x right (camera_link's -y), y down (camera_link's -z)."""
    parent, child, xyz, rpy = joint(expand_xacro(camera_mount="pilot_camera"), "camera_optical")
    assert (parent, child, xyz) == ("camera_link", "camera_optical_frame", [0, 0, 0])
    axes = rpy_matrix(rpy)              # columns: the optical frame's axes in camera_link
    assert np.allclose(axes[:, 2], [1, 0, 0]) and np.allclose(axes[:, 0], [0, -1, 0])
    assert np.allclose(axes[:, 1], [0, 0, -1])
    assert np.allclose(rpy, mount.OPTICAL_RPY)


def test_camera_link_hangs_where_the_file_says():
    pilot = mount.read("pilot_camera")
    parent, child, xyz, rpy = joint(expand_xacro(camera_mount="pilot_camera"), "camera_mount")
    assert (parent, child) == ("base_link", "camera_link")      # no vehicle: base_link
    assert np.allclose(xyz, pilot.xyz) and np.allclose(rpy, pilot.rpy)
    parent, _, _, _ = joint(expand_xacro(camera_mount="pilot_camera", vehicle="generic_workclass"),
                            "camera_mount")
    assert parent == "vehicle"
    assert mount.parent_link(pilot, False) == "base_link"
    assert mount.parent_link(pilot, True) == "vehicle"


def test_without_a_mount_the_urdf_has_no_camera():
    assert "camera" not in expand_xacro()


def test_an_unknown_name_lists_the_mounts_there():
    with pytest.raises(DataFileError) as error:
        mount.read("bow_camera")
    assert str(error.value) == ("config/camera/bow_camera.yaml: no such camera mount "
                                "(there: pilot_camera)")


GOOD = {"camera": {"parent": "vehicle", "xyz": [0.1, 0.0, 0.5], "rpy": [0.0, 0.3, 0.0],
                   "source": "measured"}}


def changed(path, value):
    document = yaml.safe_load(yaml.safe_dump(GOOD))
    target = document
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return document


#: Bad mount files and the line both readers give (after "FILE: ").
BAD = [
    ([], ["camera"], "must be a mapping of keys, not ['camera']"),
    (["lens"], 1, "lens is not a known key (known: camera)"),
    (["camera"], KeyError, "camera is missing"),
    (["camera", "heading"], 0,
     "camera.heading is not a known key (known: parent, xyz, rpy, source)"),
    (["camera", "parent"], KeyError, "camera.parent is missing"),
    (["camera", "parent"], 3, "camera.parent must be a text, not 3"),
    (["camera", "parent"], "rov frame",
     "camera.parent must be a name of letters, digits and _, not 'rov frame'"),
    (["camera", "xyz"], [0, 0], "camera.xyz must be a list of 3 numbers, not [0, 0]"),
    (["camera", "xyz"], [0, "up", 0], "camera.xyz[1] must be a number, not 'up'"),
    (["camera", "rpy"], [0, 0, float("inf")], "camera.rpy[2] must be finite, not inf"),
    (["camera", "rpy"], [float("nan"), 0, 0], "camera.rpy[0] must be finite, not nan"),
    # issue 20: 1e300 rad was taken, and put the camera's frame, and the overlay, anywhere;
    # beyond a full turn (mount.ANGLE_RAD) an angle is a typing error or degrees
    (["camera", "rpy"], [0, 1e300, 0], "camera.rpy[1] must be at most 6.28319, not 1e+300 (rad)"),
    (["camera", "rpy"], [0, 0, -25.0], "camera.rpy[2] must be at least -6.28319, not -25.0 (rad)"),
    (["camera", "xyz"], [0, 0, 1e6], "camera.xyz[2] must be at most 20, not 1000000.0 (m)"),
    (["camera", "xyz"], [-20.5, 0, 0], "camera.xyz[0] must be at least -20, not -20.5 (m)"),
    (["camera", "rpy"], KeyError, "camera.rpy is missing"),
    (["camera", "source"], " ", "camera.source must not be empty"),
]


def write(tmp_path, document):
    path = tmp_path / "mount.yaml"
    path.write_text(yaml.safe_dump(document) if not isinstance(document, list)
                    else yaml.safe_dump(document))
    return str(path)


def xacro_line(path):
    result = subprocess.run(["xacro", MODEL_XACRO, "camera_mount:=%s" % path],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    assert result.returncode != 0
    return result.stderr.decode().splitlines()[0]


@pytest.mark.parametrize("path, value, message", BAD)
def test_a_bad_mount_is_the_same_one_line_from_python_and_xacro(tmp_path, path, value, message):
    file = write(tmp_path, value if not path else changed(path, value))
    with pytest.raises(DataFileError) as error:
        mount.read(file)
    assert str(error.value) == "%s: %s" % (file, message)
    assert xacro_line(file).strip() == "error: %s: %s" % (file, message)


def test_the_bounds_are_the_vehicle_s_and_a_full_turn_and_hold_at_the_edge(tmp_path):
    assert mount.EXTENT_M == 20.0 and mount.ANGLE_RAD == 2 * math.pi
    edge = changed(["camera", "rpy"], [-2 * math.pi, 2 * math.pi, 0.0])
    edge["camera"]["xyz"] = [-20.0, 20.0, 0.0]
    file = write(tmp_path, edge)
    assert mount.read(file).rpy == (-2 * math.pi, 2 * math.pi, 0.0)
    parent, _, xyz, rpy = joint(expand_xacro(camera_mount=file), "camera_mount")
    assert xyz == [-20.0, 20.0, 0.0] and rpy == [-2 * math.pi, 2 * math.pi, 0.0]


def test_xacro_refuses_a_parent_that_is_no_link(tmp_path):
    file = write(tmp_path, changed(["camera", "parent"], "rov_frame"))
    mount.read(file)                     # a name: only the URDF knows its links
    assert xacro_line(file).startswith("error: %s: camera.parent 'rov_frame' is not a link "
                                       "of the URDF (links: base_link, " % file)
    urdf = expand_xacro(camera_mount=file, parent="rov_frame")     # the arm's own parent
    assert joint(urdf, "camera_mount")[0] == "rov_frame"


def test_every_file_of_config_camera_is_read_by_its_reader():
    """One reader per kind of file: calibrations (*_calibration.yaml), stream.yaml, and
    mounts (every other file); a file none would read would be checked by nothing."""
    from raptor_viz.camera import calibration, stream
    folder = os.path.join(PACKAGE_DIR, "config", "camera")
    kinds = {"calibration": 0, "stream": 0, "mount": 0}
    for name in sorted(os.listdir(folder)):
        assert name.endswith(".yaml"), name
        path = os.path.join(folder, name)
        if name.endswith("_calibration.yaml"):
            calibration.read(path)
            kinds["calibration"] += 1
        elif name == "stream.yaml":
            stream.settings(path)
            kinds["stream"] += 1
        else:
            assert os.path.splitext(name)[0] in mount.names()
            mount.read(path)
            kinds["mount"] += 1
    assert kinds["stream"] == 1 and kinds["calibration"] >= 1 and kinds["mount"] >= 1

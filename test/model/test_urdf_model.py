"""The URDF reproduces the thesis's measurements (Table 4.1) and limits (Table 4.2)."""
import math
import os
import re
import subprocess
import tempfile

import numpy as np
import pytest
import yaml

from conftest import PACKAGE_DIR, expand_xacro
from raptor_viz.model import data_files, transforms, urdf_model

MM = 1e-3
TABLE_4_1_TOLERANCE = 0.1 * MM

# Thesis Table 4.1, "Joint position" (relative to the previous joint), CAD frame
# (x forward, y up, z lateral), mm; typed in from the thesis, not read from our YAML.
TABLE_4_1_JOINT_POSITION_MM = {
    "shoulder_azimuth": (0.0, 0.0, 0.0),           # Link-1
    "shoulder_elevation": (152.96, 184.13, 0.0),   # Link-3
    "elbow_pivot": (5.60, 662.93, 0.0),            # Link-8
    "wrist_pitch": (139.96, -375.69, 0.0),         # Link-9
    "wrist_yaw": (0.00, -120.62, 2.26),            # Link-10
}
# Table 4.1, "Global position" of the same parts (the link each joint moves).
TABLE_4_1_GLOBAL_POSITION_MM = {
    "azimuth": (0.0, 0.0, 0.0),
    "upper_arm": (152.96, 184.13, 0.0),
    "forearm": (158.57, 847.06, 0.0),
    "wrist_pitch": (298.54, 471.36, 0.0),
    "wrist_yaw": (298.54, 350.74, 0.0),
}
# Table 4.1 rounds the global column: its sums differ from the joint column by 0.02 mm,
# and it drops Link-10's 2.26 mm lateral offset (docs/kinematics.md).
GLOBAL_COLUMN_ROUNDING = 0.03 * MM

# Table 4.2 ranges placed as in chapter 6 (6.1-6.5), degrees; wrist rotate slaved mode.
TABLE_4_2_LIMITS_DEG = {
    "shoulder_azimuth": (-135.0, 135.0),
    "shoulder_elevation": (-120.0, 0.0),
    "elbow_pivot": (0.0, 120.0),
    "wrist_pitch": (-100.0, 100.0),
    "wrist_yaw": (-100.0, 100.0),
    "wrist_rotate": (-170.0, 170.0),
}


def cad_to_rep103(p_mm):
    """The frame mapping, written out independently of kinematics.yaml: x_urdf = x_cad,
    y_urdf = -z_cad, z_urdf = y_cad, millimetres to metres."""
    x, y, z = p_mm
    return np.array([x, -z, y]) * MM


def test_joint_origins_at_zero_pose_equal_table_4_1(model):
    for name, expected_mm in TABLE_4_1_JOINT_POSITION_MM.items():
        origin = model.joints[name].xyz
        assert np.allclose(origin, cad_to_rep103(expected_mm), atol=TABLE_4_1_TOLERANCE), name
        assert np.allclose(model.joints[name].rpy, 0.0), name


def test_link_positions_at_zero_pose_equal_table_4_1_global_column(model):
    for link, expected_mm in TABLE_4_1_GLOBAL_POSITION_MM.items():
        position = model.link_poses(link, {})[0, :3, 3]
        expected = cad_to_rep103(expected_mm)
        if link == "wrist_yaw":
            expected[1] = cad_to_rep103(TABLE_4_1_JOINT_POSITION_MM["wrist_yaw"])[1]
        assert np.allclose(position, expected, atol=GLOBAL_COLUMN_ROUNDING), link


def test_links_are_the_thesis_parts_and_tool0(model):
    assert model.root == "base_link"
    assert set(model.links) == {"base_link", "azimuth", "upper_arm", "forearm", "wrist_pitch",
                                "wrist_yaw", "gripper", "jaw_left", "jaw_right", "tool0"}
    arm = [j.name for j in model.chain("gripper")]
    assert arm == list(TABLE_4_2_LIMITS_DEG)


def test_joint_limits_equal_table_4_2(model):
    for name, (lower, upper) in TABLE_4_2_LIMITS_DEG.items():
        joint = model.joints[name]
        assert joint.type == "revolute"
        assert joint.lower == pytest.approx(math.radians(lower), abs=1e-12), name
        assert joint.upper == pytest.approx(math.radians(upper), abs=1e-12), name


def test_jaw_opens_0_to_100_mm(model):
    jaw = model.joints["jaw"]
    assert jaw.type == "prismatic"
    assert (jaw.lower, jaw.upper) == (0.0, pytest.approx(0.100))


def test_wrist_rotate_velocity_is_continuous_mode_40_rpm(model):
    assert model.joints["wrist_rotate"].velocity == pytest.approx(40 * 2 * math.pi / 60, rel=1e-5)


def test_every_moving_joint_has_nonzero_velocity_and_effort(model):
    for joint in model.joints.values():
        if joint.type != "fixed":
            assert joint.velocity > 0 and joint.effort > 0, joint.name


def test_jaw_value_is_the_gap_between_symmetric_jaws(model):
    opening = 0.062
    left = model.link_poses("jaw_left", {"jaw": opening}, base="gripper")[0, :3, 3]
    right = model.link_poses("jaw_right", {"jaw": opening}, base="gripper")[0, :3, 3]
    assert left - right == pytest.approx([0.0, opening, 0.0])
    assert left + right == pytest.approx([0.0, 0.0, 0.0])
    assert model.joints["jaw_right_mimic"].mimic.joint == "jaw"
    assert [j.name for j in model.movable_joints()] == list(TABLE_4_2_LIMITS_DEG) + ["jaw"]


def test_tool0_sits_on_the_wrist_rotate_axis(model):
    rotated = model.link_poses("tool0", {"wrist_rotate": np.array([0.0, 1.0, -2.5])})
    assert np.allclose(rotated[:, :3, 3], rotated[0, :3, 3], atol=1e-12)


def test_meshes_use_package_urls_and_millimetre_scale(urdf_xml):
    meshes = re.findall(r'<mesh filename="([^"]+)" scale="([^"]+)"', urdf_xml)
    assert len(meshes) == 9
    for filename, scale in meshes:
        assert filename.startswith("package://raptor_viz/meshes/visual/"), filename
        assert scale == "0.001 0.001 0.001"
        assert os.path.isfile(os.path.join(PACKAGE_DIR, filename[len("package://raptor_viz/"):]))


def test_mesh_dir_argument_swaps_in_other_meshes():
    xml = expand_xacro(mesh_dir="package://my_cad/stl")
    assert xml.count('filename="package://my_cad/stl/') == 9


def test_arm_mounts_on_a_parent_link_at_an_origin():
    xml = expand_xacro(parent="rov_frame", mount_xyz="0.5 0 -0.3", mount_rpy="0 0 3.14159")
    mounted = urdf_model.UrdfModel(xml)
    assert mounted.root == "rov_frame"
    base = mounted.link_poses("base_link", {})[0]
    assert base[:3, 3] == pytest.approx([0.5, 0.0, -0.3])
    alone = urdf_model.UrdfModel(expand_xacro())
    tool_in_base = mounted.link_poses("tool0", {"elbow_pivot": 1.0}, base="base_link")
    assert np.allclose(tool_in_base, alone.link_poses("tool0", {"elbow_pivot": 1.0}))


def test_check_urdf_accepts_the_expanded_model(urdf_xml):
    with tempfile.NamedTemporaryFile("w", suffix=".urdf") as urdf:
        urdf.write(urdf_xml)
        urdf.flush()
        result = subprocess.run(["check_urdf", urdf.name], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, check=False)
    assert result.returncode == 0, result.stdout.decode()
    assert b"Successfully Parsed XML" in result.stdout


def comma_decimal_env():
    """An environment whose locale writes 1.5 as "1,5": the de_DE.UTF-8 that
    tools/ensure-deps compiles into build/locale, else the system's own."""
    env = dict(os.environ, LC_ALL="de_DE.UTF-8", LANG="de_DE.UTF-8")
    locale_dir = os.environ.get("LOCPATH_RAPTOR_TEST",
                                os.path.join(PACKAGE_DIR, "build", "locale"))
    if os.path.isdir(os.path.join(locale_dir, "de_DE.UTF-8")):
        env["LOCPATH"] = locale_dir
    probe = subprocess.run(["/usr/bin/python3", "-c",
                            "import locale; locale.setlocale(locale.LC_ALL, '');"
                            "print(locale.format_string('%.1f', 1.5))"],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    assert probe.stdout.strip() == b"1,5", \
        "no de_DE.UTF-8 locale: run tools/ensure-deps (or locale-gen de_DE.UTF-8)"
    return env


def test_expanded_urdf_is_identical_under_a_comma_decimal_locale(urdf_xml):
    assert expand_xacro(env=comma_decimal_env()) == urdf_xml


def test_urdfdom_reads_the_same_numbers_under_a_comma_decimal_locale(urdf_xml):
    """urdf_to_graphviz prints every joint origin as urdfdom parsed it."""
    german = comma_decimal_env()
    outputs = []
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "raptor.urdf")
        with open(path, "w") as stream:
            stream.write(urdf_xml)
        for env in (dict(os.environ, LC_ALL="C"), german):
            subprocess.run(["urdf_to_graphviz", path, os.path.join(folder, "out")], env=env,
                           cwd=folder, stdout=subprocess.DEVNULL, check=True)
            with open(os.path.join(folder, "out.gv")) as graph:
                outputs.append(graph.read())
    assert "0.15296" in outputs[0]
    assert outputs[0] == outputs[1]


def continuous_limits_file(folder):
    """A copy of joint_limits.yaml with wrist rotate in continuous mode (the data sheet's
    0-40 rpm), as joint_limits_interface writes it: has_position_limits false, no range."""
    limits = data_files.load_yaml("joint_limits.yaml")
    entry = limits["joint_limits"]["wrist_rotate"]
    entry["has_position_limits"] = False
    del entry["min_position"], entry["max_position"]
    path = os.path.join(folder, "joint_limits.yaml")
    with open(path, "w") as stream:
        yaml.safe_dump(limits, stream)
    return path


def test_wrist_rotate_without_position_limits_is_a_continuous_joint(urdf_xml, tmp_path):
    xml = expand_xacro(limits_file=continuous_limits_file(str(tmp_path)))
    continuous = urdf_model.UrdfModel(xml)
    rotate = continuous.joints["wrist_rotate"]
    assert rotate.type == "continuous"
    assert (rotate.lower, rotate.upper) == (None, None)
    assert rotate.velocity == pytest.approx(40 * 2 * math.pi / 60, rel=1e-5)
    assert [j.type for n, j in continuous.joints.items() if n != "wrist_rotate"] == \
        [j.type for n, j in urdf_model.UrdfModel(urdf_xml).joints.items() if n != "wrist_rotate"]
    turned = continuous.link_poses("tool0", {"wrist_rotate": math.radians(400.0)})
    assert np.allclose(turned, continuous.link_poses("tool0", {"wrist_rotate": math.radians(40.0)}))
    with tempfile.NamedTemporaryFile("w", suffix=".urdf") as urdf:
        urdf.write(xml)
        urdf.flush()
        result = subprocess.run(["check_urdf", urdf.name], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, check=False)
    assert result.returncode == 0, result.stdout.decode()


def visual_origins(xml):
    return re.findall(r'<visual>\s*<origin rpy="([^"]+)" xyz="([^"]+)"/>', xml)


def test_the_meshes_turn_by_the_cad_frames_rotation_by_default(urdf_xml):
    origins = visual_origins(urdf_xml)
    assert len(origins) == 9
    for rpy, _ in origins:
        rotation = transforms.rpy_matrix([float(v) for v in rpy.split()])
        for axis in np.eye(3):   # a CAD-frame direction lands where cad_to_rep103 puts it
            assert rotation @ axis == pytest.approx(cad_to_rep103(axis) / MM, abs=1e-12)


def test_mesh_rpy_sets_every_visual_origins_rotation_and_nothing_else(urdf_xml):
    thesis = "0 0 -1.5707963267948966"    # Code 5.1's rpy="0 0 -${pi/2}"
    xml = expand_xacro(mesh_rpy=thesis)
    origins = visual_origins(xml)
    assert len(origins) == 9
    assert {rpy for rpy, _ in origins} == {"0.0 0.0 -1.5707963267948966"}
    assert [xyz for _, xyz in origins] == [xyz for _, xyz in visual_origins(urdf_xml)]
    assert re.sub(r'<visual>\s*<origin rpy="[^"]+"', "", xml) == \
        re.sub(r'<visual>\s*<origin rpy="[^"]+"', "", urdf_xml)


def test_a_link_s_mesh_visual_is_its_file_placement_and_scale(model):
    """What the overlays draw a link with (health, clearance, preview markers)."""
    visual = model.visual("forearm")
    assert visual.filename.endswith("/link-8.stl")
    assert visual.scale == (0.001, 0.001, 0.001)
    assert len(visual.xyz) == 3 and len(visual.rpy) == 3
    assert model.visual("tool0") is None

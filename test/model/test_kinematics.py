"""The D-H model (thesis Table 3.1, eqs. 3.17-3.19) agrees with the URDF it is derived with."""
import math

import numpy as np
import pytest

from raptor_viz.model import data_files, kinematics, transforms

POSITION_TOLERANCE = 1e-9   # m: both are exact models of the same numbers
ANGLE_TOLERANCE = 1e-9      # rad

#: URDF link whose frame origin is D-H origin o_i (and whose joint axis is z_i).
DH_ORIGIN_LINKS = ("azimuth", "upper_arm", "forearm", "wrist_pitch", "wrist_yaw", "gripper")


@pytest.fixture(scope="module")
def table():
    return kinematics.load_dh_table()


def random_configurations(model, count, seed):
    rng = np.random.default_rng(seed)
    bounds = [(model.joints[n].lower, model.joints[n].upper) for n in kinematics.ARM_JOINTS]
    return np.column_stack([rng.uniform(low, high, count) for low, high in bounds])


def as_positions(q):
    return {name: q[:, i] for i, name in enumerate(kinematics.ARM_JOINTS)}


def test_dh_table_has_the_structure_of_table_3_1(table):
    assert np.degrees(table.alpha) == pytest.approx([90, 0, 0, 90, -90, 0])
    # Table 3.1's zeros, except the documented deviations d1 and d4.
    assert table.a[4] == 0 and table.a[5] == 0
    assert table.d[1] == 0 and table.d[2] == 0 and table.d[4] == 0
    assert set(kinematics.DEVIATIONS) == {"d1", "d4", "theta_offset"}


def test_dh_lengths_follow_from_table_4_1(table):
    assert table.a == pytest.approx([0.15296, math.hypot(5.60, 662.93) / 1000,
                                     math.hypot(139.96, 375.69) / 1000, 0.12062, 0, 0])
    assert table.d == pytest.approx([0.18413, 0, 0, 0.00226, 0, 0.360])


def test_tool0_of_dh_model_equals_urdf_over_the_joint_limits(model, table):
    q = random_configurations(model, 2000, seed=1)
    urdf = model.link_poses("tool0", as_positions(q))
    dh = kinematics.forward(q, table)
    assert np.abs(urdf[:, :3, 3] - dh[:, :3, 3]).max() < POSITION_TOLERANCE
    assert transforms.rotation_error(urdf[:, :3, :3], dh[:, :3, :3]).max() < ANGLE_TOLERANCE


def test_dh_frames_lie_on_the_urdf_joint_axes(model, table):
    q = random_configurations(model, 500, seed=2)
    frames = kinematics.forward_frames(q, table)
    for i, (joint, link) in enumerate(zip(kinematics.ARM_JOINTS, DH_ORIGIN_LINKS)):
        origin = model.link_poses(link, as_positions(q))[:, :3, 3]
        axis = model.joint_axis_in_root(joint, as_positions(q))
        assert np.abs(origin - frames[:, i, :3, 3]).max() < POSITION_TOLERANCE, joint
        assert np.abs(axis - frames[:, i, :3, 2]).max() < ANGLE_TOLERANCE, joint


def test_a_one_millimetre_error_in_a2_is_detected(model, table):
    q = random_configurations(model, 200, seed=3)
    wrong = table._replace(a=table.a + np.array([0, 1e-3, 0, 0, 0, 0]))
    urdf = model.link_poses("tool0", as_positions(q))
    error = np.abs(urdf[:, :3, 3] - kinematics.forward(q, wrong)[:, :3, 3]).max()
    assert error > 0.5e-3


def test_a_changed_measurement_changes_the_dh_table():
    geometry = data_files.load_yaml("kinematics.yaml")
    geometry["joint_offsets_mm"]["elbow_pivot"][1] += 1.0
    changed = kinematics.dh_table_from_geometry(geometry)
    assert changed.a[1] == pytest.approx(kinematics.load_dh_table().a[1] + 1e-3, abs=1e-6)


def test_out_of_plane_geometry_is_refused():
    geometry = data_files.load_yaml("kinematics.yaml")
    geometry["joint_offsets_mm"]["elbow_pivot"][2] = 3.0
    with pytest.raises(ValueError, match="plane"):
        kinematics.dh_table_from_geometry(geometry)


def test_vectorised_forward_equals_one_configuration_at_a_time(model, table):
    q = random_configurations(model, 50, seed=4)
    one_by_one = np.array([kinematics.forward(row, table) for row in q])
    assert np.allclose(kinematics.forward(q, table), one_by_one)
    assert np.allclose(kinematics.forward(q, table), kinematics.forward_frames(q, table)[:, 6])


def test_forward_gives_rigid_transforms(model, table):
    poses = kinematics.forward(random_configurations(model, 100, seed=5), table)
    rotations = poses[:, :3, :3]
    assert np.allclose(rotations @ np.transpose(rotations, (0, 2, 1)), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(rotations), 1.0)
    assert np.allclose(poses[:, 3], [0, 0, 0, 1])


def test_rotation_error_measures_small_and_large_angles():
    def about_z(angle):
        c, s = math.cos(angle), math.sin(angle)
        return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    for angle in (1e-10, 1e-6, 0.5, 3.0):
        assert transforms.rotation_error(np.eye(3), about_z(angle)) == \
            pytest.approx(angle, rel=1e-6)


def test_forward_refuses_a_wrong_number_of_joints(table):
    with pytest.raises(ValueError, match="6 joint angles"):
        kinematics.forward(np.zeros(5), table)


def test_homogeneous_turns_a_tf_quaternion_into_the_same_rotation():
    half = math.sqrt(0.5)
    pose = transforms.homogeneous((1.0, 2.0, 3.0), (0.0, 0.0, half, half))   # 90 deg about z
    assert np.allclose(pose[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    assert np.allclose(pose[:3, 3], [1, 2, 3])

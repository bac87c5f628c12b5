"""raptor_state_publisher's transforms compose to the D-H model and to the URDF's own poses."""
import math

import numpy as np
import pytest

from raptor_viz.model import joint_transforms, kinematics, transforms, urdf_model

POSITION_TOLERANCE = 1e-12   # m: the same arithmetic in another order
ANGLE_TOLERANCE = 1e-12      # rad
DH_TOLERANCE = 1e-9          # m and rad, as test_kinematics: an independent model


@pytest.fixture(scope="module")
def tree(model):
    return joint_transforms.JointTransforms(model)


def compose(tree, positions, tip):
    """Pose of `tip` in base_link from the static and moving transforms alone, the way tf
    chains them (child -> parent lookup up to the root)."""
    moving, not_finite = tree.moving(positions)
    assert not not_finite
    by_child = {t.child: t for t in tree.static + moving}
    pose = np.eye(4)
    link = tip
    while link in by_child:
        transform = by_child[link]
        pose = transforms.homogeneous(transform.translation, transform.rotation) @ pose
        link = transform.parent
    assert link == "base_link"
    return pose


def random_configurations(model, count, seed, margin=0.0):
    """Joint values over the limits, widened by `margin` rad: a measured value outside a
    limit is shown as measured, so its tf must be right too."""
    rng = np.random.default_rng(seed)
    names = [j.name for j in model.movable_joints()]
    rows = []
    for _ in range(count):
        rows.append({n: float(rng.uniform(model.joints[n].lower - margin,
                                          model.joints[n].upper + margin)) for n in names})
    return rows


def test_tool0_equals_dh_model_inside_and_outside_the_limits(model, tree):
    table = kinematics.load_dh_table()
    for positions in random_configurations(model, 300, seed=7, margin=0.5):
        q = np.array([[positions[n] for n in kinematics.ARM_JOINTS]])
        dh = kinematics.forward(q, table)[0]
        ours = compose(tree, positions, "tool0")
        assert np.abs(ours[:3, 3] - dh[:3, 3]).max() < DH_TOLERANCE
        assert transforms.rotation_error(ours[:3, :3], dh[:3, :3]) < DH_TOLERANCE


def test_every_link_equals_the_urdf_model_including_the_mimic_jaws(model, tree):
    for positions in random_configurations(model, 100, seed=8):
        for link in model.links:
            expected = model.link_poses(link, positions)[0]
            ours = compose(tree, positions, link)
            assert np.abs(ours[:3, 3] - expected[:3, 3]).max() < POSITION_TOLERANCE, link
            assert transforms.rotation_error(ours[:3, :3], expected[:3, :3]) \
                < ANGLE_TOLERANCE, link


def test_a_wrong_joint_value_is_caught(model, tree):
    """The comparison above can fail: 1 mrad on the elbow moves tool0 by about 1 mm."""
    positions = random_configurations(model, 1, seed=9)[0]
    table = kinematics.load_dh_table()
    q = np.array([[positions[n] for n in kinematics.ARM_JOINTS]])
    positions["elbow_pivot"] += 1e-3
    assert np.abs(compose(tree, positions, "tool0")[:3, 3]
                  - kinematics.forward(q, table)[0][:3, 3]).max() > 1e-4


def test_fixed_joints_are_static_and_every_other_joint_moves(model, tree):
    static = {(t.parent, t.child) for t in tree.static}
    fixed = {(j.parent, j.child) for j in model.joints.values() if j.type == "fixed"}
    assert static == fixed and ("gripper", "tool0") in static
    assert set(tree.moving_joint_names) == {j.name for j in model.joints.values()
                                             if j.type != "fixed"}


def test_joints_missing_from_the_message_are_left_out_not_zeroed(model, tree):
    transforms, _ = tree.moving({"elbow_pivot": 0.3})
    assert [t.child for t in transforms] == [model.joints["elbow_pivot"].child]


def test_a_mimic_joint_follows_its_master(model, tree):
    mimics = [j for j in model.joints.values() if j.mimic is not None]
    assert mimics, "the jaws are mimic joints"
    for joint in mimics:
        transforms, _ = tree.moving({joint.mimic.joint: 0.04})
        assert joint.child in [t.child for t in transforms]


def test_a_value_that_is_not_finite_is_reported_and_gets_no_transform(tree):
    transforms, not_finite = tree.moving({"wrist_yaw": float("nan"), "elbow_pivot": 0.1})
    assert not_finite == ["wrist_yaw"]
    assert all(all(math.isfinite(v) for v in t.translation + t.rotation) for t in transforms)
    assert len(transforms) == 1


@pytest.mark.parametrize("angle", [0.0, 0.3, math.pi / 2, math.pi - 1e-9, math.pi])
@pytest.mark.parametrize("axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, -2, 0.5)])
def test_quaternion_from_matrix_inverts_homogeneous_for_every_branch(angle, axis):
    rotation = transforms.axis_angle_matrices(axis, [angle])[0]
    q = transforms.quaternion_from_matrix(rotation)
    assert math.isclose(sum(v * v for v in q), 1.0, rel_tol=1e-12)
    assert q[3] >= 0.0
    assert np.allclose(transforms.homogeneous((0, 0, 0), q)[:3, :3], rotation, atol=1e-12)


def test_unsupported_joint_types_are_refused(urdf_xml):
    xml = urdf_xml.replace('type="revolute"', 'type="floating"', 1)
    with pytest.raises(ValueError, match="unsupported type"):
        joint_transforms.JointTransforms(urdf_model.UrdfModel(xml))


def test_a_mimic_of_a_mimic_is_refused_not_left_without_tf(urdf_xml, model):
    mimic = next(j for j in model.joints.values() if j.mimic is not None)
    other = next(j for j in model.joints.values()
                 if j.mimic is None and j.type == "revolute" and j.name != mimic.mimic.joint)
    xml = urdf_xml.replace('<joint name="%s" type="revolute">' % other.name,
                           '<joint name="%s" type="revolute"><mimic joint="%s"/>'
                           % (other.name, mimic.name))
    assert xml != urdf_xml
    with pytest.raises(ValueError, match="itself a mimic"):
        joint_transforms.JointTransforms(urdf_model.UrdfModel(xml))

"""display/stamps.py: what tf is given and takes (found by test/fuzz_topics.test)."""
import math

import pytest

from raptor_viz.display import stamps

NOW = 1798000000.0     # 2026-12


@pytest.mark.parametrize("stamp", [2.0 ** 31, 4.0e9, 2.0 ** 32 - 1, math.inf, math.nan])
def test_a_stamp_from_2038_on_is_refused_whatever_the_clock(stamp):
    assert "2038" in stamps.refusal(stamp, NOW)
    assert "2038" in stamps.refusal(stamp, 0.0)          # no clock yet (use_sim_time)


@pytest.mark.parametrize("ahead", [10.5, 3600.0, 1e6])
def test_a_stamp_far_ahead_of_the_clock_is_refused(ahead):
    assert "ahead of this node's clock" in stamps.refusal(NOW + ahead, NOW)


@pytest.mark.parametrize("stamp", [0.0, 1.0, NOW - 1e6, NOW, NOW + 9.9, stamps.MAX_STAMP_S - 1])
def test_stamps_tf_takes_are_taken(stamp):
    now = NOW if stamp < NOW + 10 else 0.0     # the last one: no clock to compare with
    assert stamps.refusal(stamp, now) is None


def test_without_a_clock_only_the_last_second_applies():
    assert stamps.refusal(NOW + 1e6, 0.0) is None
    assert stamps.refusal(float(stamps.MAX_STAMP_S), 0.0) is None
    assert stamps.refusal(float(stamps.MAX_STAMP_S + 1), 0.0) is not None


@pytest.mark.parametrize("translation, rotation", [
    ((math.inf, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
    ((0.0, -math.inf, 0.0), (0.0, 0.0, 0.0, 1.0)),
    ((0.0, 0.0, math.nan), (0.0, 0.0, 0.0, 1.0)),
    ((0.0, 0.0, 0.0), (math.nan, 0.0, 0.0, 1.0)),
    ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, math.inf)),
])
def test_a_transform_that_is_not_finite_is_refused(translation, rotation):
    assert "not finite" in stamps.transform_refusal(NOW, NOW, translation, rotation)


def test_a_finite_transform_with_a_good_stamp_is_taken_and_a_bad_stamp_refused():
    pose = ((0.1, -0.2, 1e6), (0.0, 0.0, 0.0, 1.0))
    assert stamps.transform_refusal(NOW, NOW, *pose) is None
    assert "2038" in stamps.transform_refusal(2.0 ** 31, NOW, *pose)


TREE = {"gripper": "wrist_yaw", "tool0": "gripper"}


@pytest.mark.parametrize("parent, child", [("junk", "tool0"), ("base_link", "tool0"),
                                           ("", "gripper"), ("/wrist_pitch", "/gripper")])
def test_an_arm_frame_under_another_parent_is_refused(parent, child):
    reason = stamps.reparented(parent, child, TREE)
    assert reason is not None and TREE[child.lstrip("/")] in reason


@pytest.mark.parametrize("parent, child", [("gripper", "tool0"), ("/gripper", "/tool0"),
                                           ("world", "base_link"), ("junk", "camera")])
def test_its_own_parent_and_frames_the_tree_does_not_hold_are_taken(parent, child):
    assert stamps.reparented(parent, child, TREE) is None


def test_the_tree_is_the_urdf_s(arm_xml):
    from raptor_viz.model import urdf_model
    urdf = urdf_model.UrdfModel(arm_xml)
    tree = stamps.parents(urdf)
    assert (tree["tool0"], tree["gripper"], tree["azimuth"]) == ("gripper", "wrist_yaw",
                                                                 "base_link")
    assert urdf.root not in tree and len(tree) == len(urdf.joints)

"""A 4x4 pose back to the translation and quaternion tf and geometry_msgs carry
(model/transforms.py: translation_quaternion, the inverse of homogeneous)."""
import math

import numpy as np
import pytest

from raptor_viz.model import transforms


def random_quaternions(count, seed=22):
    q = np.random.default_rng(seed).normal(size=(count, 4))
    return q / np.linalg.norm(q, axis=1)[:, None]


def test_a_pose_gives_back_its_translation_and_quaternion():
    for q in random_quaternions(200):
        translation = tuple(np.random.default_rng(int(abs(q[0]) * 1e6)).normal(size=3))
        back, rotation = transforms.translation_quaternion(
            transforms.homogeneous(translation, q))
        assert back == pytest.approx(translation, abs=1e-12)
        # q and -q are one rotation; the one given back has w >= 0
        expected = q if q[3] >= 0 else -q
        assert rotation == pytest.approx(tuple(expected), abs=1e-9)
        assert rotation[3] >= 0.0


def test_the_numbers_are_plain_floats_for_a_message():
    translation, rotation = transforms.translation_quaternion(np.eye(4))
    assert translation == (0.0, 0.0, 0.0) and rotation == (0.0, 0.0, 0.0, 1.0)
    assert all(type(v) is float for v in translation + tuple(rotation))


def test_a_turn_about_z_is_read_as_one():
    half = math.sqrt(0.5)
    pose = np.eye(4)
    pose[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]      # 90 deg about z
    pose[:3, 3] = (1.0, 2.0, 3.0)
    translation, rotation = transforms.translation_quaternion(pose)
    assert translation == (1.0, 2.0, 3.0)
    assert rotation == pytest.approx((0.0, 0.0, half, half))

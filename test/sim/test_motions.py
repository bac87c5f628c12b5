"""The chapter 6 motions: whole ranges, the elbow where the thesis sets it, and a
programme that stays within the velocity limits and never jumps."""
import math

import numpy as np
import pytest

from raptor_viz.model import joints, kinematics
from raptor_viz.sim import motions

LIMITS = joints.load()
RANGES = joints.ranges(LIMITS)


@pytest.mark.parametrize("joint", kinematics.ARM_JOINTS)
def test_each_sweep_covers_the_joints_whole_range_and_only_it(joint):
    i = kinematics.ARM_JOINTS.index(joint)
    q = np.array([motions.single_joint_sweep(joint, t, RANGES[joint])
                  for t in np.linspace(0, motions.SWEEP_PERIOD_S, 1201)])
    assert q[:, i].min() == pytest.approx(RANGES[joint][0], abs=1e-4)
    assert q[:, i].max() == pytest.approx(RANGES[joint][1], abs=1e-4)
    assert q[0, i] == pytest.approx(q[-1, i])      # starts and ends at rest
    elbow = math.pi / 2 if joint in ("shoulder_elevation", "wrist_pitch", "wrist_yaw") else 0.0
    for k, name in enumerate(kinematics.ARM_JOINTS):
        if k != i:
            expected = elbow if name == "elbow_pivot" else 0.0
            assert np.all(q[:, k] == expected), name


def test_code_5_7_stays_within_the_limits():
    for t in np.linspace(0, 20, 2001):
        for name, value in zip(kinematics.ARM_JOINTS, motions.code_5_7(t)):
            lower, upper = RANGES[name]
            assert lower - 1e-12 <= value <= upper + 1e-12, (name, t)


@pytest.fixture(scope="module")
def programme_samples():
    programme = motions.Programme(LIMITS)
    dt = 0.01
    t = np.arange(0.0, programme.period * 1.05, dt)
    return programme, t, np.array([programme(x) for x in t]), dt


def test_the_programme_never_exceeds_a_velocity_limit(programme_samples):
    _, _, q, dt = programme_samples
    speed = np.abs(np.diff(q, axis=0)) / dt
    for i, name in enumerate(kinematics.ARM_JOINTS):
        assert speed[:, i].max() <= LIMITS[name].velocity, name


def test_the_programme_stays_within_the_limits(programme_samples):
    _, _, q, _ = programme_samples
    for i, name in enumerate(kinematics.ARM_JOINTS):
        assert q[:, i].min() >= RANGES[name][0] - 1e-9 and q[:, i].max() <= RANGES[name][1] + 1e-9


def test_the_programme_sweeps_every_joint_over_its_whole_range(programme_samples):
    _, _, q, _ = programme_samples
    for i, name in enumerate(kinematics.ARM_JOINTS):
        assert q[:, i].min() == pytest.approx(RANGES[name][0], abs=0.01), name
        assert q[:, i].max() == pytest.approx(RANGES[name][1], abs=0.01), name


def test_unknown_motions_are_refused():
    with pytest.raises(ValueError):
        motions.motion("sweep:knee", LIMITS)

"""The workspace section (raptor_viz.reach.workspace): the data sheet's 1.64 m as its
horizontal extreme, and key numbers that no random pose within the limits exceeds."""
import math

import numpy as np
import pytest

from raptor_viz.model import joints, kinematics
from raptor_viz.reach import workspace

#: Thesis Figure 4.2 / section 6.3: the data sheet's maximum horizontal reach (m).
DATA_SHEET_REACH_M = 1.64


@pytest.fixture(scope="module")
def section():
    return workspace.Section()


@pytest.fixture(scope="module")
def numbers(section):
    return section.key_numbers()


@pytest.fixture(scope="module")
def random_tool0():
    registry = joints.load()
    lower = [registry[name].lower for name in kinematics.ARM_JOINTS]
    upper = [registry[name].upper for name in kinematics.ARM_JOINTS]
    q = np.random.default_rng(5).uniform(lower, upper, (200000, 6))
    return kinematics.forward(q, kinematics.load_dh_table())[:, :3, 3]


def test_the_max_horizontal_reach_is_the_data_sheets(numbers):
    assert numbers.max_horizontal_reach == pytest.approx(DATA_SHEET_REACH_M, abs=1e-4)
    # thesis 6.3: with the elbow at its 120 deg limit
    assert numbers.argmax_reach[1] == pytest.approx(math.radians(120.0), abs=1e-9)


def test_no_random_pose_beats_the_key_numbers(numbers, random_tool0):
    horizontal = np.hypot(random_tool0[:, 0], random_tool0[:, 1])
    assert horizontal.max() <= numbers.max_horizontal_reach + 1e-9
    assert random_tool0[:, 2].max() <= numbers.max_height + 1e-9
    assert random_tool0[:, 2].min() >= numbers.lowest_point - 1e-9
    assert horizontal.min() >= numbers.min_reach - 1e-9
    # and they are extremes the random poses come near (not loose bounds)
    assert numbers.max_horizontal_reach - horizontal.max() < 0.02
    assert numbers.max_height - random_tool0[:, 2].max() < 0.02
    assert random_tool0[:, 2].min() - numbers.lowest_point < 0.02


def test_the_section_is_the_fk_of_its_joints(section):
    q = section.grid((0.5, 0.5, 0.5, 0.5))
    full = np.zeros((len(q), 6))
    full[:, 1:5] = q
    assert np.allclose(section.positions(q), kinematics.forward(full, section.table)[:, :3, 3])
    bounds = np.array(section.bounds)
    assert np.all(q >= bounds[:, 0]) and np.all(q <= bounds[:, 1])


def test_the_nearest_point_of_a_reachable_target_is_itself(section):
    target = kinematics.forward(np.array([0.7, -0.9, 1.0, 0.2, 0.3, 0.0]), section.table)[:3, 3]
    distance, q = workspace.nearest_point(section, target)
    assert distance < 1e-4
    assert np.linalg.norm(kinematics.forward(q, section.table)[:3, 3] - target) < 1e-4


def test_occupancy_marks_the_cells_of_the_samples():
    r = np.array([0.0, 0.105, 1.0])
    z = np.array([0.0, 0.0, -0.5])
    grid, (r0, z0) = workspace.occupancy(r, z, cell=0.1)
    assert grid.sum() == 3
    assert grid[int((0.0 - z0) / 0.1), int((0.105 - r0) / 0.1)]

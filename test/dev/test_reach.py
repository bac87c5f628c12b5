"""The model reaches the data sheet's 1.64 m horizontally, with the elbow at 120 deg (6.3)."""
import math

import numpy as np
import pytest

from raptor_viz.model import data_files, kinematics
from raptor_viz_dev import reach
from sweeps import samples

DATA_SHEET_REACH = 1.64     # m, thesis Figure 4.2 and section 6.3
REACH_TOLERANCE = 0.02      # relative, as the issue asks
#: The search's first grid: 8 deg steps (173,000 poses, 0.9 s) in make test, the
#: function's own 4 deg (2.5 million, 8 s) in make test-long. The reach is smooth with
#: one maximum, and the four refinements find the same one from either: 1.6399923 m with
#: the elbow at 120.000 deg (within 1e-8 m of each other).
COARSE_STEP = samples(math.radians(8.0), math.radians(4.0))


@pytest.fixture(scope="module")
def urdf_reach(model):
    bounds = [(model.joints[n].lower, model.joints[n].upper) for n in reach.REACH_JOINTS]

    def tool_position(q):
        positions = {name: q[:, i] for i, name in enumerate(reach.REACH_JOINTS)}
        return model.link_poses("tool0", positions)[:, :3, 3]

    return reach.max_horizontal_reach(tool_position, bounds, coarse_step=COARSE_STEP)


def test_max_horizontal_reach_is_1_64_m(urdf_reach):
    distance, _ = urdf_reach
    assert distance == pytest.approx(DATA_SHEET_REACH, rel=REACH_TOLERANCE)


def test_max_reach_is_reached_with_the_elbow_at_120_deg(urdf_reach):
    _, joints = urdf_reach
    elbow = joints[reach.REACH_JOINTS.index("elbow_pivot")]
    assert math.degrees(elbow) == pytest.approx(120.0, abs=0.5)


def test_the_tool_length_is_the_one_the_reach_implies():
    geometry = data_files.load_yaml("kinematics.yaml")
    derived = reach.tool_length_for_reach(kinematics.joint_offsets_urdf(geometry),
                                          DATA_SHEET_REACH, math.radians(120.0))
    assert geometry["tool_length_mm"] / 1000 == pytest.approx(derived, abs=0.1e-3)


def test_reach_search_finds_a_known_maximum():
    """The search itself: a reach function with its maximum at a known point."""
    target = np.array([0.3, -0.2])

    def tool_position(q):
        distance = 2.0 - np.sum((q - target) ** 2, axis=1)
        return np.column_stack([distance, np.zeros(len(q)), np.zeros(len(q))])

    distance, best = reach.max_horizontal_reach(tool_position, [(-1, 1), (-1, 1)])
    assert distance == pytest.approx(2.0, abs=1e-6)
    assert best == pytest.approx(target, abs=1e-3)

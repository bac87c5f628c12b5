"""Inverse kinematics (raptor_viz.reach.ik): FK(IK(target)) == target for random
reachable targets (1,000 in make test: a branch or region the closed form gets wrong in
0.5 % of the joint space is hit with a chance of 99.3 %; 10,000 in make test-long,
test/sweeps.py), every solution within the limits, the branches ranked from the current
pose, and targets out of reach answered with how far and which limit blocks."""
import copy
import math

import numpy as np
import pytest

from raptor_viz.model import data_files, joints, kinematics, transforms
from raptor_viz.reach import ik, workspace
from sweeps import samples

TARGETS = samples(1000, 10000)


@pytest.fixture(scope="module")
def solver():
    return ik.Solver()


@pytest.fixture(scope="module")
def random_configurations(solver):
    """Targets made by FK of random joint vectors within the limits (so: reachable)."""
    q = np.random.default_rng(11).uniform(solver.lower, solver.upper, (TARGETS, 6))
    return q, kinematics.forward(q, solver.table)


def within_limits(solver, q):
    return bool(np.all(q >= solver.lower - 1e-12) and np.all(q <= solver.upper + 1e-12))


def test_position_only_reaches_every_random_reachable_target(solver, random_configurations):
    q, poses = random_configurations
    worst, unsolved = 0.0, []
    for i in range(TARGETS):
        result = solver.solve_position(poses[i][:3, 3])
        if not result.solutions:
            unsolved.append(i)
            continue
        for solution in result.solutions:
            assert within_limits(solver, solution.q), (i, solution)
        reached = kinematics.forward(np.array([s.q for s in result.solutions]), solver.table)
        worst = max(worst, float(np.max(np.linalg.norm(reached[:, :3, 3] - poses[i][:3, 3],
                                                         axis=1))))
    assert not unsolved, "no solution for %d targets, e.g. q = %s" % (len(unsolved),
                                                                       q[unsolved[0]])
    assert worst < 1e-6, worst


def test_full_pose_reaches_every_random_reachable_target(solver, random_configurations):
    """Position within 1e-6 m and orientation within 1e-6 rad, and the configuration the
    target was made from is among the branches (the closed form misses none)."""
    q, poses = random_configurations
    worst_m = worst_rad = 0.0
    for i in range(TARGETS):
        result = solver.solve_pose(poses[i])
        assert result.solutions, "no solution for q = %s" % q[i]
        found = np.array([s.q for s in result.solutions])
        assert all(within_limits(solver, s) for s in found)
        reached = kinematics.forward(found, solver.table)
        worst_m = max(worst_m, float(np.max(np.linalg.norm(
            reached[:, :3, 3] - poses[i][:3, 3], axis=1))))
        worst_rad = max(worst_rad, float(np.max(transforms.rotation_error(
            reached[:, :3, :3], poses[i][:3, :3]))))
        assert np.min(np.max(np.abs(ik.wrap(found - q[i])), axis=1)) < 1e-6, (q[i], found)
    assert worst_m < 1e-6 and worst_rad < 1e-6, (worst_m, worst_rad)


def test_solutions_are_ranked_by_distance_from_the_current_pose(solver):
    """Within the Raptor's limits most targets have one branch (a full pose: one in 500;
    the elbow and wrist flips need angles beyond the limits); position-only targets
    within reach of both the front and the back azimuth branch have two. From either
    pose, that pose comes first."""
    q = np.random.default_rng(3).uniform(solver.lower, solver.upper, (500, 6))
    poses = kinematics.forward(q, solver.table)
    two = [i for i in range(len(q)) if len(solver.solve_position(poses[i][:3, 3]).solutions) >= 2]
    assert len(two) >= 3
    for i in two[:3]:
        first = solver.solve_position(poses[i][:3, 3], q[i]).solutions
        assert np.allclose(first[0].q, q[i], atol=1e-9)      # the current wrist kept
        assert first[0].distance < 1e-9
        assert [s.distance for s in first] == sorted(s.distance for s in first)
        other = first[1].q
        again = solver.solve_position(poses[i][:3, 3], other).solutions
        assert np.allclose(again[0].q, other, atol=1e-9)
        assert {s.branch.split("/")[0] for s in again} == {"front", "back"}
    full = solver.solve_pose(poses[two[0]], q[two[0]])
    assert np.allclose(full.solutions[0].q, q[two[0]], atol=1e-9)


def test_position_only_without_a_current_pose_is_ranked_from_the_middle_of_the_ranges(solver):
    pose = kinematics.forward(np.array([0.4, -0.8, 1.1, 0.3, -0.5, 0.7]), solver.table)
    result = solver.solve_position(pose[:3, 3])
    middle = solver.default_current()
    assert [s.distance for s in result.solutions] == sorted(
        float(np.sqrt(np.sum((s.q - middle) ** 2))) for s in result.solutions)


def beyond_reach(solver, beyond):
    """The envelope's most distant point, pushed `beyond` (m) out horizontally."""
    numbers = workspace.Section().key_numbers()
    q = np.zeros(6)
    q[1:5] = numbers.argmax_reach
    p = kinematics.forward(q, solver.table)[:3, 3]
    out = p.copy()
    out[:2] *= (numbers.max_horizontal_reach + beyond) / math.hypot(p[0], p[1])
    return out


@pytest.mark.parametrize("beyond", [0.01, 0.1, 0.5])
def test_a_target_beyond_the_full_reach_has_no_solution_and_says_how_far(solver, beyond):
    """The envelope's most distant point, pushed out horizontally: `beyond` out of reach.
    Up to the links' full length (1.698 m, the elbow straight) the elbow's 120 deg limit
    is what stops it; beyond that the links are too short."""
    out = beyond_reach(solver, beyond)
    result = solver.solve_position(out)
    assert result.solutions == []
    assert result.unreachable.reason == ("joint limits" if beyond < 0.05 else "out of reach")
    assert result.unreachable.distance == pytest.approx(beyond, abs=1e-4)
    assert "elbow_pivot" in result.unreachable.blocking     # stretched out: elbow at 120 deg
    assert np.linalg.norm(kinematics.forward(result.unreachable.closest_q, solver.table)[:3, 3]
                          - out) == pytest.approx(result.unreachable.distance, abs=1e-9)


#: The section's sampling for the distance out of reach: elevation and elbow in 2 deg
#: steps, 1.7 million samples (workspace.SECTION_STEPS, 1 deg: 6.6 million, 7 s, in make
#: test-long). The nearest sample is within 0.7 mm of the answer for the four targets
#: (0.12 mm at 1 deg), well inside the 6 mm allowed: an answer farther than the envelope's
#: nearest point by more than that fails, as one nearer than the envelope.
ENVELOPE_STEPS = samples(tuple(math.radians(deg) for deg in (2.0, 2.0, 5.0, 20.0)),
                         workspace.SECTION_STEPS)


def test_the_distance_out_of_reach_is_the_nearest_of_the_envelope(solver):
    """Against a fine sampling of the section, turned by azimuth onto each target: the
    answer is never farther than the nearest sample (it is the envelope's nearest point),
    and not nearer than the sampling's resolution allows."""
    r, z, _ = workspace.Section().sample(ENVELOPE_STEPS)
    for target in [(3.0, 0.0, 0.3), (0.0, 0.0, -2.0), (0.0, -2.0, 1.0), (-1.0, 1.5, 1.8)]:
        result = solver.solve_position(target)
        assert result.solutions == [], target
        sampled = np.min(np.hypot(np.abs(r) - math.hypot(*target[:2]), z - target[2]))
        assert sampled - 0.006 <= result.unreachable.distance <= sampled + 1e-9, target


@pytest.mark.parametrize("target", [(-1.9, 0.4, -0.6), (-2.5, -0.3, 0.5)])
def test_behind_the_azimuth_s_range_the_distance_is_that_of_a_brute_force_search(
        solver, target):
    """A target beyond the azimuth's +-135 deg: the nearest point has the azimuth at a
    limit and is measured in 3D, not in the section's plane. Against every section sample
    turned to every azimuth within the limits in 5 deg steps, the limits among them (0.5
    deg in make test-long: the same distance, as the nearest has the azimuth at a limit):
    never farther, and not nearer than that sampling's resolution. (nearest_point once
    scored only samples whose aligned azimuth fitted: 1.287 m for the first target, the
    truth 0.833 m.)"""
    section = solver.section()
    p = section.positions(section.grid(workspace.NUMBERS_STEPS))
    low, high = section.azimuth_range
    brute = np.inf
    for azimuth in np.arange(low, high + 1e-12, math.radians(samples(5.0, 0.5))):
        c, s = math.cos(azimuth), math.sin(azimuth)
        turned = np.stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1], p[:, 2]], 1)
        brute = min(brute, float(np.min(np.linalg.norm(turned - np.array(target), axis=1))))
    result = solver.solve_position(target)
    assert result.solutions == []
    assert brute - 0.01 <= result.unreachable.distance <= brute + 1e-9


def narrowed_azimuth(limit):
    document = copy.deepcopy(data_files.load_yaml("joint_limits.yaml"))
    entry = document["joint_limits"][kinematics.ARM_JOINTS[0]]
    entry["min_position"], entry["max_position"] = -limit, limit
    return joints.from_yaml(document)


def test_a_target_beyond_a_joint_limit_names_the_joint(solver):
    narrow = ik.Solver(registry=narrowed_azimuth(math.radians(10.0)))
    target = kinematics.forward(np.array([math.radians(90.0), -0.8, 1.1, 0.3, 0.0, 0.0]),
                                solver.table)[:3, 3]
    assert solver.solve_position(target).solutions           # the full arm reaches it
    result = narrow.solve_position(target)
    assert result.solutions == []
    assert result.unreachable.reason == "joint limits"
    assert kinematics.ARM_JOINTS[0] in result.unreachable.blocking
    assert result.unreachable.distance > 0.1
    assert narrow.solve_pose(kinematics.forward(np.array([math.radians(90.0), -0.8, 1.1,
                                                          0.3, 0.0, 0.0]), solver.table)
                             ).solutions == []


def test_an_orientation_out_of_reach_at_a_reachable_position_says_so(solver):
    """The approach straight up with the tool low in front needs pitch beyond 100 deg."""
    pose = np.eye(4)
    pose[:3, 3] = (0.8, 0.0, -0.6)
    result = solver.solve_pose(pose)
    assert solver.solve_position(pose[:3, 3]).solutions
    assert result.solutions == []
    assert result.unreachable.reason == "joint limits"
    assert result.unreachable.distance == 0.0
    assert result.unreachable.blocking
    # the position alone, as solve_pose found it on the way (raptor_preview shows it)
    alone = solver.solve_position(pose[:3, 3])
    assert [s.branch for s in result.position.solutions] == [s.branch for s in alone.solutions]
    np.testing.assert_allclose(result.position.solutions[0].q, alone.solutions[0].q)


def test_a_pose_out_of_reach_carries_its_position_s_result_as_is(solver):
    pose = np.eye(4)
    pose[:3, 3] = beyond_reach(solver, 0.3)
    result = solver.solve_pose(pose)
    assert result.solutions == [] and result.position.solutions == []
    assert result.position.unreachable is result.unreachable
    assert result.unreachable.distance == pytest.approx(0.3, abs=1e-4)


class Asked(object):
    """A cancelled() for the solver: counts the questions, says True from the `at`-th."""

    def __init__(self, at=None):
        self.at, self.calls = at, 0

    def __call__(self):
        self.calls += 1
        return self.at is not None and self.calls >= self.at


def test_a_search_out_of_reach_is_given_up_at_the_step_cancelled_says_so(solver):
    """raptor_preview asks whether a newer target came at each step of a search: one
    beyond a joint limit takes seconds (DLS from every branch), and the newest target is
    the one to answer. Never cancelled, the answer is the one without the question (as
    test_a_target_beyond_the_full_reach_has_no_solution_and_says_how_far has it)."""
    out = beyond_reach(solver, 0.02)
    never = Asked()
    result = solver.solve_position(out, cancelled=never)
    assert result.solutions == [] and result.unreachable.reason == "joint limits"
    assert result.unreachable.distance == pytest.approx(0.02, abs=1e-4)
    assert "elbow_pivot" in result.unreachable.blocking
    assert never.calls > 100                 # asked all along the search
    for at in (1, never.calls // 2):
        cancelled = Asked(at)
        with pytest.raises(ik.Superseded):
            solver.solve_position(out, cancelled=cancelled)
        assert cancelled.calls == at         # given up at once, not at the search's end
    pose = np.eye(4)
    pose[:3, 3] = out
    with pytest.raises(ik.Superseded):
        solver.solve_pose(pose, cancelled=Asked(1))


class RecordingClearance(object):
    """What a ClearanceEngine offers the solver: evaluate({joint: value}). It answers the
    distance of tool0's x from 1 m, so that the test sees the right pose was passed."""

    def __init__(self, table):
        self.table = table
        self.calls = []

    def evaluate(self, positions):
        self.calls.append(dict(positions))
        q = np.array([positions[name] for name in kinematics.ARM_JOINTS])
        return float(kinematics.forward(q, self.table)[0, 3] - 1.0)


def test_each_solution_carries_the_clearance_of_its_pose(solver):
    engine = RecordingClearance(solver.table)
    checked = ik.Solver(clearance=engine, extra_positions={"jaw": 0.05})
    target = kinematics.forward(np.array([0.2, -0.8, 1.1, 0.3, -0.5, 0.7]), solver.table)
    result = checked.solve_pose(target)
    assert len(engine.calls) == len(result.solutions) >= 1
    assert all(call["jaw"] == 0.05 for call in engine.calls)
    for solution in result.solutions:
        assert solution.clearance == pytest.approx(target[0, 3] - 1.0, abs=1e-9)
    assert all(s.clearance is None for s in solver.solve_pose(target).solutions)


# -- targets the solver refuses ---------------------------------------------------------
#: What once reached the arithmetic and ended in a TypeError from _blocking (issue 20):
#: nan, an infinity, or a coordinate whose square overflows.
BAD_VALUES = [math.nan, math.inf, -math.inf, 1e300]
REACHABLE_TARGET = (1.2, 0.0, 0.3)


def refusal_pattern(axis, value):
    if math.isfinite(value):
        return r"^target %s = %s m: beyond any reach " % ("xyz"[axis], "1e\\+300")
    return r"^target %s is not finite: %s$" % ("xyz"[axis], repr(value).replace("+", "\\+"))


@pytest.mark.parametrize("value", BAD_VALUES)
@pytest.mark.parametrize("axis", range(3))
def test_a_position_not_finite_or_beyond_any_reach_is_refused_naming_it(solver, axis, value):
    target = list(REACHABLE_TARGET)
    target[axis] = value
    with pytest.raises(ValueError, match=refusal_pattern(axis, value)) as refused:
        solver.solve_position(target)
    assert isinstance(refused.value, ik.TargetRefused)
    pose = np.eye(4)
    pose[:3, 3] = target
    with pytest.raises(ik.TargetRefused, match=refusal_pattern(axis, value)):
        solver.solve_pose(pose)
    # and the solver is none the worse for it
    assert solver.solve_position(REACHABLE_TARGET).solutions


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("entry", [(0, 0), (1, 2), (2, 1)])
def test_an_orientation_not_finite_is_refused_naming_the_entry(solver, entry, value):
    pose = np.eye(4)
    pose[:3, 3] = REACHABLE_TARGET
    pose[entry] = value
    with pytest.raises(ValueError, match=r"^target orientation r%d%d is not finite: "
                       % entry) as refused:
        solver.solve_pose(pose)
    assert isinstance(refused.value, ik.TargetRefused)


@pytest.mark.parametrize("rotation", [2.0 * np.eye(3), np.zeros((3, 3)),
                                      np.diag([1.0, 1.0, -1.0])])
def test_a_matrix_that_is_no_rotation_is_refused(solver, rotation):
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = REACHABLE_TARGET
    with pytest.raises(ik.TargetRefused, match="^target orientation is no rotation"):
        solver.solve_pose(pose)


def test_the_farthest_target_is_a_thousand_arm_lengths_of_the_d_h_table(solver,
                                                                        random_configurations):
    """The bound comes from the model (kinematics.yaml through the D-H table), not a
    number of its own: the links end to end, which no pose's tool0 exceeds."""
    table = solver.table
    assert solver.full_length_m == pytest.approx(np.sum(np.abs(table.a)) +
                                                 np.sum(np.abs(table.d)), abs=1e-12)
    poses = random_configurations[1]
    assert np.max(np.linalg.norm(poses[:, :3, 3], axis=1)) <= solver.full_length_m
    assert solver.full_length_m > workspace.Section().key_numbers().max_horizontal_reach
    assert solver.farthest_target_m == pytest.approx(ik.FARTHEST_TARGET_ARM_LENGTHS *
                                                     solver.full_length_m)


def test_up_to_the_farthest_target_the_answer_is_out_of_reach_and_finite(solver):
    """Just inside the bound a target is answered (out of reach by about its distance
    less the reach), just beyond it refused; the bound is on the distance, so a target
    whose coordinates are each inside it can still be beyond it."""
    inside = 0.999 * solver.farthest_target_m
    for direction in [(1.0, 0.0, 0.0), (0.0, 0.0, -1.0), (-0.6, 0.0, 0.8)]:
        target = inside * np.array(direction)
        result = solver.solve_position(target)
        assert result.solutions == [] and result.unreachable.reason == "out of reach"
        assert inside - solver.full_length_m <= result.unreachable.distance <= inside
        assert np.all(np.isfinite(result.unreachable.closest_q))
    with pytest.raises(ik.TargetRefused, match=r"^target x = \d+ m: beyond any reach"):
        solver.solve_position((1.001 * solver.farthest_target_m, 0.0, 0.0))
    each_inside = 0.8 * solver.farthest_target_m
    with pytest.raises(ik.TargetRefused, match=r"^target \d+ m from base_link: beyond any"):
        solver.solve_position((each_inside, each_inside, 0.0))


@pytest.mark.parametrize("value", [1e300, -1.7e308, 1.0000001e6])
def test_a_current_pose_beyond_any_reading_is_refused_not_a_nan_answer(solver, value):
    """Found by fuzz_topics.test: a measured 1e300 made every distance inf, and the
    solver's own check then raised FloatingPointError in raptor_preview's worker."""
    current = solver.default_current()
    current[1] = value
    with pytest.raises(ValueError, match="^current pose shoulder_elevation is beyond any reading"):
        solver.solve_position(REACHABLE_TARGET, current)
    current[1] = 1e6     # the bound itself is taken, and answered finite
    result = solver.solve_position(REACHABLE_TARGET, current)
    assert result.solutions and all(np.isfinite(s.distance) for s in result.solutions)


@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_a_current_pose_not_finite_is_refused_naming_the_joint(solver, value):
    current = solver.default_current()
    current[5] = value
    with pytest.raises(ValueError, match="^current pose wrist_rotate is not finite"):
        solver.solve_position(REACHABLE_TARGET, current)
    with pytest.raises(ValueError, match="^current pose wrist_rotate is not finite"):
        solver.solve_pose(kinematics.forward(np.zeros(6), solver.table), current)


def test_an_answer_that_is_not_finite_is_never_returned(solver, monkeypatch):
    """The last guard: whatever went wrong inside, no NaN is handed on."""
    broken = ik.Solver()
    nan_q = np.full(6, math.nan)
    monkeypatch.setattr(broken, "_solve_position", lambda target, current, _=None: ik.Result(
        [], ik.Unreachable(math.nan, [], nan_q, "out of reach")))
    with pytest.raises(FloatingPointError, match="not finite"):
        broken.solve_position(REACHABLE_TARGET)

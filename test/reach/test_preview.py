"""The preview of a target (raptor_viz.reach.preview): verdicts, the best solution, the
deltas from the measured pose (the continuous wrist the short way), the flags and their
severity, the clearance (a stand-in engine, and the real one when coal is there), and the
workspace outline the envelope marker draws."""
import collections
import copy
import math

import numpy as np
import pytest

from continuous_limits import continuous_registry
from raptor_viz.display import health_markers
from raptor_viz.link import severity
from raptor_viz.model import data_files, joints, kinematics
from raptor_viz.reach import ik, preview, workspace

MEASURED = np.array([0.1, -0.5, 1.0, 0.3, 0.0, 0.2])
TARGET_Q = np.array([0.3, -0.6, 1.2, 0.4, 0.2, 0.0])

FakeClearance = collections.namedtuple("FakeClearance", "distance pair level")


class StandInEngine(object):
    """evaluate({joint: value}) as a ClearanceEngine: the answer `level` for every pose,
    with the pair forearm - vehicle/porch, and the positions it was asked about."""

    def __init__(self, level, distance):
        self.level, self.distance = level, distance
        self.calls = []

    def evaluate(self, positions):
        self.calls.append(dict(positions))
        return FakeClearance(self.distance, ("forearm", "vehicle/porch"), self.level)


@pytest.fixture(scope="module")
def solver():
    return ik.Solver()


@pytest.fixture(scope="module")
def child_links(model):
    """joint -> the link it moves, from the package's URDF (conftest's model)."""
    return health_markers.joint_child_links(model)


@pytest.fixture(scope="module")
def previewer(solver, child_links):
    return preview.Previewer(solver, child_links, "no engine in this test")


def fk(q, solver):
    return kinematics.forward(np.asarray(q, dtype=float), solver.table)


def test_a_reachable_position_gives_the_solution_and_the_deltas_from_the_measured_pose(
        previewer, solver):
    target = fk(TARGET_Q, solver)[:3, 3]
    result = previewer.preview(MEASURED, position=target)
    assert result.verdict == preview.REACHABLE and result.has_solution
    assert result.position_only and result.out_of_reach_m == 0.0
    assert np.linalg.norm(fk(result.solution, solver)[:3, 3] - target) < 1e-9
    np.testing.assert_allclose(result.delta, result.solution - MEASURED, atol=1e-12)
    np.testing.assert_array_equal(result.measured, MEASURED)
    # the best is the first of the solver's ranking from the measured pose
    np.testing.assert_allclose(result.solution,
                               solver.solve_position(target, MEASURED).solutions[0].q)
    assert result.text.startswith("reachable")
    assert "clearance not checked (no engine in this test)" in result.text
    assert not result.clearance_checked


def test_a_full_pose_is_reached_and_an_unreachable_orientation_falls_back_to_the_position(
        previewer, solver):
    pose = fk(TARGET_Q, solver)
    result = previewer.preview(MEASURED, pose=pose)
    assert result.verdict == preview.REACHABLE and not result.position_only
    reached = fk(result.solution, solver)
    np.testing.assert_allclose(reached, pose, atol=1e-6)
    # straight up with the tool low in front: the pitch would go beyond its 100 deg
    turned = np.eye(4)
    turned[:3, 3] = (0.8, 0.0, -0.6)
    result = previewer.preview(MEASURED, pose=turned)
    assert result.verdict == preview.REACHABLE and result.has_solution
    assert result.position_only
    assert "orientation not reachable: position only" in result.text
    assert np.linalg.norm(fk(result.solution, solver)[:3, 3] - turned[:3, 3]) < 1e-9


def test_a_pose_out_of_reach_is_searched_for_once(previewer, solver, monkeypatch):
    """The position of a pose out of reach is searched for by solve_pose on its way: the
    preview takes that answer, not a second search of the same seconds."""
    numbers = workspace.Section().key_numbers()
    q = np.zeros(6)
    q[1:5] = numbers.argmax_reach
    pose = fk(q, solver)
    pose[:2, 3] *= (numbers.max_horizontal_reach + 0.5) / math.hypot(*pose[:2, 3])
    searches = []
    fallback = solver._fallback
    monkeypatch.setattr(solver, "_fallback",
                        lambda *a, **k: searches.append(1) or fallback(*a, **k))
    result = previewer.preview(MEASURED, pose=pose)
    assert result.verdict == preview.OUT_OF_REACH
    assert result.out_of_reach_m == pytest.approx(0.5, abs=1e-4)
    assert len(searches) == 1


def test_a_target_or_none_of_it_is_refused(previewer):
    with pytest.raises(ValueError, match="neither"):
        previewer.preview(MEASURED)
    with pytest.raises(ValueError, match="both"):
        previewer.preview(MEASURED, position=(1, 0, 0), pose=np.eye(4))


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, 1e300])
@pytest.mark.parametrize("axis", range(3))
def test_a_target_the_solver_refuses_is_refused_by_the_preview(previewer, solver, axis,
                                                               value):
    """No Preview (and no NaN in one) for a target that is not finite or beyond any
    reach: ik.TargetRefused, for the node to show; the next target is answered."""
    target = fk(TARGET_Q, solver)
    target[axis, 3] = value
    for given in ({"position": target[:3, 3]}, {"pose": target}):
        with pytest.raises(ValueError, match="^target %s " % "xyz"[axis]) as refused:
            previewer.preview(MEASURED, **given)
        assert isinstance(refused.value, ik.TargetRefused)
        assert preview.refused_text(refused.value).startswith("refused: target %s "
                                                              % "xyz"[axis])
    assert previewer.preview(MEASURED, position=fk(TARGET_Q, solver)[:3, 3]).has_solution


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("index", range(4))
def test_a_dragged_orientation_not_finite_is_refused_naming_its_component(index, value):
    quaternion = [0.0, 0.0, 0.0, 1.0]
    quaternion[index] = value
    with pytest.raises(ik.TargetRefused, match="^target orientation %s is not finite: "
                       % "xyzw"[index]):
        preview.target_pose((1.2, 0.0, 0.3), quaternion)
    with pytest.raises(ik.TargetRefused, match="^target y is not finite"):
        preview.target_pose((1.2, value, 0.3), (0.0, 0.0, 0.0, 1.0))


def test_a_dragged_pose_is_normalised_and_a_zero_quaternion_refused():
    half_turn = preview.target_pose((1.2, 0.0, 0.3), (0.0, 0.0, 3.0, 0.0))
    np.testing.assert_allclose(half_turn[:3, :3], np.diag([-1.0, -1.0, 1.0]), atol=1e-15)
    huge = preview.target_pose((0.0, 0.0, 0.0), (0.0, 0.0, 1e300, 1e300))
    assert np.all(np.isfinite(huge)) and abs(huge[0, 1] + 1.0) < 1e-12   # a quarter turn
    with pytest.raises(ik.TargetRefused, match="no rotation"):
        preview.target_pose((1.2, 0.0, 0.3), (0.0, 0.0, 0.0, 0.0))


def test_a_failed_solve_says_what_failed():
    assert preview.failed_text(TypeError("'NoneType' object is not iterable")) == \
        "failed: TypeError: 'NoneType' object is not iterable (see raptor_preview's log)"
    assert preview.REFUSED_LEVEL == severity.ERROR     # as a target out of reach


def test_a_target_beyond_the_reach_says_by_how_much(previewer, solver):
    """The envelope's farthest point pushed 0.5 m out horizontally: 0.5 m out of reach."""
    numbers = workspace.Section().key_numbers()
    q = np.zeros(6)
    q[1:5] = numbers.argmax_reach
    p = fk(q, solver)[:3, 3]
    far = p.copy()
    far[:2] *= (numbers.max_horizontal_reach + 0.5) / math.hypot(p[0], p[1])
    result = previewer.preview(MEASURED, position=far)
    assert result.verdict == preview.OUT_OF_REACH and not result.has_solution
    assert result.out_of_reach_m == pytest.approx(0.5, abs=1e-4)
    assert result.text.startswith("out of reach by 0.500 m")
    assert result.link_levels == {}          # the preview arm does not move: not coloured
    np.testing.assert_allclose(result.delta, result.solution - MEASURED, atol=1e-12)


def narrowed_azimuth(limit):
    document = copy.deepcopy(data_files.load_yaml("joint_limits.yaml"))
    entry = document["joint_limits"][kinematics.ARM_JOINTS[0]]
    entry["min_position"], entry["max_position"] = -limit, limit
    return joints.from_yaml(document)


def test_a_target_behind_a_limit_names_the_joint_and_flags_it_red(solver, child_links):
    narrow = preview.Previewer(ik.Solver(registry=narrowed_azimuth(math.radians(10.0))),
                               child_links)
    target = fk([math.radians(90.0), -0.8, 1.1, 0.3, 0.0, 0.0], solver)[:3, 3]
    result = narrow.preview(np.zeros(6), position=target)
    assert result.verdict == preview.BLOCKED_BY_LIMIT and not result.has_solution
    azimuth = kinematics.ARM_JOINTS[0]
    assert result.text.startswith("blocked by the limit of %s" % azimuth)
    assert result.joint_flags[0] == preview.FLAG_BLOCKED
    assert result.joint_levels[0] == severity.ERROR
    assert result.out_of_reach_m > 0.1


def test_limit_flags_at_near_and_clear_of_a_limit(solver):
    upper = solver.upper[2]                          # the elbow's 120 deg
    names = kinematics.ARM_JOINTS
    for offset, flag in ((0.0, preview.FLAG_AT_LIMIT), (0.5 * ik.AT_LIMIT, preview.FLAG_AT_LIMIT),
                         (math.radians(3.0), preview.FLAG_NEAR_LIMIT),
                         (math.radians(10.0), preview.FLAG_NONE)):
        q = MEASURED.copy()
        q[2] = upper - offset
        flags = preview.limit_flags(q, solver.lower, solver.upper)
        assert flags[2] == flag, offset
        assert [f for i, f in enumerate(flags) if i != 2] == [preview.FLAG_NONE] * 5
    # a joint without limits is never near one
    wrist = ik.Solver(registry=continuous_registry())
    q = MEASURED.copy()
    q[5] = 1e6
    assert preview.limit_flags(q, wrist.lower, wrist.upper)[5] == preview.FLAG_NONE
    assert preview.limit_flags(q, wrist.lower, wrist.upper, blocking=[names[5]])[5] == \
        preview.FLAG_BLOCKED


def test_the_flags_levels_are_the_severity_tables():
    """Amber for at or near a limit, red for blocked: severity's numbers and colours."""
    assert preview.FLAG_LEVELS[preview.FLAG_NEAR_LIMIT] == severity.WARN
    assert preview.FLAG_LEVELS[preview.FLAG_AT_LIMIT] == severity.WARN
    assert preview.FLAG_LEVELS[preview.FLAG_BLOCKED] == severity.ERROR
    assert preview.FLAG_LEVELS[preview.FLAG_NONE] == severity.OK
    assert set(preview.FLAG_LEVELS.values()) <= set(severity.LEVEL_NAMES)


def test_a_solution_at_a_limit_colours_the_link_that_joint_moves(previewer, solver):
    q = TARGET_Q.copy()
    q[2] = solver.upper[2] - math.radians(2.0)       # the elbow near its limit
    result = previewer.preview(q, pose=fk(q, solver))
    assert result.verdict == preview.REACHABLE
    assert result.joint_flags[2] == preview.FLAG_NEAR_LIMIT
    assert result.link_levels == {"forearm": severity.WARN}
    assert "elbow_pivot near limit" in result.text


def test_deltas_take_the_continuous_wrist_the_short_way():
    measured = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 3.1])
    solution = np.array([0.0, 0.0, 0.0, 0.0, 0.0, -3.1])
    continuous = np.array([False] * 5 + [True])
    delta = preview.deltas(solution, measured, continuous)
    assert delta[5] == pytest.approx(2 * math.pi - 6.2)           # +0.083, across the wrap
    assert preview.deltas(solution, measured, np.zeros(6, bool))[5] == pytest.approx(-6.2)
    # a measured wrist many turns round: still the short way
    measured[5] = -3.1 + 4 * 2 * math.pi + 0.1
    assert preview.deltas(solution, measured, continuous)[5] == pytest.approx(-0.1)


def test_a_continuous_wrist_measured_turns_away_gets_a_delta_within_half_a_turn(solver,
                                                                              child_links):
    wrist = preview.Previewer(ik.Solver(registry=continuous_registry()), child_links)
    measured = MEASURED.copy()
    measured[5] = 2.5 + 3 * 2 * math.pi                 # three turns and 2.5 rad
    pose = fk(np.append(TARGET_Q[:5], -2.9), solver)    # wrist rotate at -2.9 rad
    result = wrist.preview(measured, pose=pose)
    assert result.verdict == preview.REACHABLE and not result.position_only
    assert abs(result.delta[5]) <= math.pi
    assert result.delta[5] == pytest.approx(ik.wrap(-2.9 - 2.5), abs=1e-6)   # +0.88 rad
    np.testing.assert_allclose(fk(measured + result.delta, solver), pose, atol=1e-6)


def test_a_pose_in_contact_everywhere_is_reachable_only_in_collision(solver, child_links):
    engine = StandInEngine(severity.ERROR, -0.01)
    checked = preview.Previewer(ik.Solver(clearance=engine), child_links)
    result = checked.preview(MEASURED, position=fk(TARGET_Q, solver)[:3, 3], jaw=0.04)
    assert result.verdict == preview.IN_COLLISION and result.has_solution
    assert result.text.startswith("reachable only in collision: forearm - vehicle/porch")
    assert result.collision_pair == ("forearm", "vehicle/porch")
    assert result.link_levels["forearm"] == severity.ERROR
    assert "vehicle/porch" not in result.link_levels        # not a link of the preview arm
    assert result.clearance_checked and result.clearance_level == severity.ERROR
    assert all(call["jaw"] == 0.04 for call in engine.calls)
    assert preview.NOT_CHECKED not in result.text


def test_a_close_pair_is_amber_and_still_reachable(solver, child_links):
    checked = preview.Previewer(ik.Solver(clearance=StandInEngine(severity.WARN, 0.03)),
                                child_links)
    result = checked.preview(MEASURED, position=fk(TARGET_Q, solver)[:3, 3])
    assert result.verdict == preview.REACHABLE
    assert result.link_levels == {"forearm": severity.WARN}
    assert "close: forearm - vehicle/porch 30 mm" in result.text
    assert "jaws checked closed (no jaw value measured)" in result.text


def test_the_real_clearance_engine_finds_the_folded_arm_in_contact(model, child_links):
    """With coal, the package's engine: tool0 pulled in over the base has every branch
    in contact; the pair is named and its links coloured red."""
    engine, reason = preview.clearance_engine(model)
    if engine is None:
        pytest.skip(reason)
    checked = preview.Previewer(ik.Solver(clearance=engine), child_links)
    result = checked.preview(MEASURED, position=(0.0, 0.0, 0.1), jaw=0.02)
    assert result.verdict == preview.IN_COLLISION, result.text
    assert result.collision_pair is not None
    assert set(result.collision_pair) & set(result.link_levels)
    assert all(result.link_levels[b] == severity.ERROR for b in result.collision_pair
               if b in result.link_levels)
    free = checked.preview(MEASURED, position=fk(TARGET_Q, ik.Solver())[:3, 3], jaw=0.02)
    assert free.verdict == preview.REACHABLE and free.clearance_checked
    assert preview.NOT_CHECKED not in free.text


def test_the_envelope_outline_is_the_sections_boundary(solver):
    section = solver.section()
    outline = preview.envelope_outline(section)
    assert outline.ndim == 2 and outline.shape[1] == 2 and len(outline) > 100
    np.testing.assert_allclose(outline[0], outline[-1])            # closed
    numbers = section.key_numbers()
    cell = 0.02
    assert outline[:, 0].max() == pytest.approx(numbers.max_horizontal_reach, abs=2 * cell)
    assert outline[:, 1].max() == pytest.approx(numbers.max_height, abs=2 * cell)
    assert outline[:, 1].min() == pytest.approx(numbers.lowest_point, abs=2 * cell)
    placed = preview.turned(outline, math.radians(90.0))
    np.testing.assert_allclose(placed[:, 0], 0.0, atol=1e-12)
    np.testing.assert_allclose(placed[:, 1], outline[:, 0])
    np.testing.assert_allclose(placed[:, 2], outline[:, 1])


def test_the_contour_is_the_same_without_contourpy():
    """Ubuntu 20.04's matplotlib 3.1 has no contourpy: matplotlib's own contour gives the
    envelope's outline there, and it must be the same line."""
    x, y = np.linspace(-1.0, 1.0, 41), np.linspace(-0.5, 1.5, 51)
    values = (np.hypot(*np.meshgrid(x, y - 0.5)) < 0.7).astype(float)
    with_contourpy = preview.contour_lines(x, y, values, 0.5)
    without = preview.contour_lines(x, y, values, 0.5, use_contourpy=False)
    assert len(with_contourpy) == len(without) == 1
    assert with_contourpy[0].shape == without[0].shape
    # one closed loop, which each may start at another of its points

    def points(line):
        return set(map(tuple, np.round(line, 9)))
    assert points(with_contourpy[0]) == points(without[0])

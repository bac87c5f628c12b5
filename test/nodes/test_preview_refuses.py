"""raptor_preview (nodes/preview.py) refuses a target that is not finite or beyond any
reach (issue 20): one throttled warning, the preview withdrawn with "PREVIEW refused: ..."
in the colour of a target out of reach, and the next target solved as usual; a solve
that raises is logged with its traceback and the worker thread goes on. Driven without
a master, as test_preview_markers.py does (its helpers)."""
import math
import threading
import time

import numpy as np
import pytest
import rospy
from geometry_msgs.msg import Point, PointStamped, Pose, Quaternion
from visualization_msgs.msg import InteractiveMarkerFeedback, Marker

from raptor_viz.display import preview_markers
from raptor_viz.link import severity
from raptor_viz.model import kinematics
from raptor_viz.nodes import preview
from raptor_viz.reach import ik, workspace
from test_preview_markers import (MEASURED, TARGET_Q, arm_markers, make_node,
                                  measured_state, solve_click)

pytestmark = pytest.mark.usefixtures("ros_wall_clock")

BAD_VALUES = [math.nan, math.inf, -math.inf, 1e300]
NEVER = type("Never", (), {"is_set": lambda self: False})()
REFUSED_RGBA = severity.rgba(severity.ERROR, 0.95)


@pytest.fixture
def logged(monkeypatch):
    """The node's throttled log calls: [(level, period, text)]."""
    calls = []
    monkeypatch.setattr(rospy, "logwarn_throttle",
                        lambda period, text: calls.append(("warn", period, text)))
    monkeypatch.setattr(rospy, "logerr_throttle",
                        lambda period, text: calls.append(("error", period, text)))
    return calls


@pytest.fixture
def node(arm_xml, preview_xml):
    """A node that has shown "PREVIEW reachable" for a click: what a refusal replaces."""
    made = make_node(arm_xml, preview_xml)
    result = solve_click(made, TARGET_Q)
    assert result.has_solution
    assert verdict(made).startswith("PREVIEW reachable")
    return made


def verdict(node):
    """The verdict text last drawn. Under the node's lock: the worker publishes an answer
    on raptor/preview and then its markers in one hold of it, so that a test that saw the
    answer must not read the markers of the target before."""
    with node.lock:
        (text,) = [m for m in node.markers_out.messages[-1].markers
                   if m.ns == preview_markers.VERDICT_NS]
    return text.text


def reachable_point():
    return kinematics.forward(np.array(TARGET_Q), kinematics.load_dh_table())[:3, 3]


def clicked(position, frame="base_link"):
    message = PointStamped(point=Point(*[float(v) for v in position]))
    message.header.frame_id = frame
    return message


def dragged(position, quaternion=(0.0, 0.0, 0.0, 1.0)):
    feedback = InteractiveMarkerFeedback(event_type=InteractiveMarkerFeedback.POSE_UPDATE,
                                         pose=Pose(position=Point(*position),
                                                   orientation=Quaternion(*quaternion)))
    feedback.header.frame_id = "base_link"
    return feedback


def assert_withdrawn(node, start):
    """The last markers are the refusal alone: DELETEALL (the preview arm and the target
    sphere go), then the text above the measured jaws in an out-of-reach target's red."""
    array = node.markers_out.messages[-1]
    assert [(m.action, m.ns) for m in array.markers] == [(Marker.DELETEALL, ""),
                                                         (Marker.ADD, preview_markers.VERDICT_NS)]
    assert array.markers[0].header.frame_id == "base_link"
    text = array.markers[1]
    assert text.text.startswith(start), text.text
    assert (text.color.r, text.color.g, text.color.b, text.color.a) == \
        pytest.approx(REFUSED_RGBA)
    table = kinematics.load_dh_table()
    tool0 = kinematics.forward(np.array(MEASURED), table)[:3, 3]
    top = kinematics.forward_frames(np.array(MEASURED), table)[:, 2, 3].max()
    np.testing.assert_allclose([text.pose.position.x, text.pose.position.y,
                                text.pose.position.z - preview_markers.TEXT_LIFT_M],
                               [tool0[0], tool0[1], max(tool0[2], top)], atol=1e-9)
    assert arm_markers(array) == []


def assert_next_target_solved(node):
    """A good target after the refusal: solved, shown, on tf again."""
    states = len(node.joints_out.messages)
    node.on_clicked_point(clicked(reachable_point()))
    target, measured = node.next_target(NEVER)
    assert target[0] == "position"
    assert node.solve(target[0], target[1], *measured).has_solution
    assert verdict(node).startswith("PREVIEW reachable")
    assert len(node.joints_out.messages) == states + 1


@pytest.mark.parametrize("value", BAD_VALUES)
@pytest.mark.parametrize("axis", range(3))
def test_a_click_not_finite_or_beyond_any_reach_is_refused_and_the_next_one_solved(
        node, logged, axis, value):
    previews, states = len(node.previews_out.messages), len(node.joints_out.messages)
    position = list(reachable_point())
    position[axis] = value
    node.on_clicked_point(clicked(position))
    assert_withdrawn(node, "PREVIEW refused: target %s " % "xyz"[axis])
    assert node.pending is None                     # nothing for the worker to solve
    node.repeat()                                   # the old solution is not repeated
    assert len(node.joints_out.messages) == states
    # one answer on raptor/preview: none, saying why, so the console drops the old verdict
    assert len(node.previews_out.messages) == previews + 1
    answer = node.previews_out.messages[-1]
    assert answer.verdict == answer.NO_ANSWER and not answer.has_solution
    assert "PREVIEW " + answer.text == verdict(node) and not answer.name
    assert logged == [("warn", preview.WARNING_PERIOD, "raptor_preview: target refused: "
                       + verdict(node)[len("PREVIEW refused: "):])]
    assert_next_target_solved(node)


@pytest.mark.parametrize("value", BAD_VALUES)
@pytest.mark.parametrize("axis", range(3))
def test_a_drag_to_a_position_not_finite_or_beyond_any_reach_is_refused(node, logged, axis,
                                                                         value):
    position = list(reachable_point())
    position[axis] = value
    node.on_feedback(dragged(position))
    assert_withdrawn(node, "PREVIEW refused: target %s " % "xyz"[axis])
    assert node.pending is None and len(logged) == 1
    assert_next_target_solved(node)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("index", range(4))
def test_a_drag_to_an_orientation_not_finite_is_refused(node, logged, index, value):
    quaternion = [0.0, 0.0, 0.0, 1.0]
    quaternion[index] = value
    node.on_feedback(dragged(reachable_point(), quaternion))
    assert_withdrawn(node, "PREVIEW refused: target orientation %s is not finite: "
                     % "xyzw"[index])
    assert node.pending is None and [level for level, _, _ in logged] == ["warn"]
    assert_next_target_solved(node)


def test_a_click_that_tf_puts_beyond_any_reach_is_refused(arm_xml, preview_xml,
                                                          logged):
    made = make_node(arm_xml, preview_xml)
    made.on_joint_state(measured_state(made))
    far = np.eye(4)
    far[0, 3] = 1e300
    made.lookup = lambda target, source: far
    made.on_clicked_point(clicked((0.0, 0.0, 0.0), frame="far_away"))
    assert_withdrawn(made, "PREVIEW refused: target x = 1e+300 m: beyond any reach")


def test_a_drag_of_refusals_logs_through_the_throttle_once_each(node, logged):
    """Every refusal goes through the throttled call (rospy lets one a WARNING_PERIOD
    through): a drag sending dozens a second does not flood the log."""
    for _ in range(20):
        node.on_feedback(dragged((math.nan, 0.0, 0.3)))
    assert len(logged) == 20
    assert {(level, period) for level, period, _ in logged} == {
        ("warn", preview.WARNING_PERIOD)}


def test_a_refusal_while_an_older_target_is_solved_is_not_overwritten(node, logged):
    """The worker took a good target; a refused one comes while it is solved: the old
    solve is given up (ik.Superseded, which the worker's loop takes), its answer is not
    shown over the refusal, and it is not solved again when the arm moves."""
    node.request(("position", reachable_point()))
    target, measured = node.next_target(NEVER)
    node.on_clicked_point(clicked((math.nan, 0.0, 0.3)))
    with pytest.raises(ik.Superseded):
        node.solve(target[0], target[1], *measured)
    assert_withdrawn(node, "PREVIEW refused: target x is not finite")
    moved = np.array(MEASURED) + 0.01
    node.clock.now += 10.0
    node.on_joint_state(measured_state(node, moved))
    stop_soon = type("Soon", (), {"calls": 0, "is_set": lambda s: setattr(
        s, "calls", s.calls + 1) or s.calls > 2})()
    assert node.next_target(stop_soon) is None


def wait_for(condition, timeout=30.0):
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.01)


@pytest.fixture
def worker(node):
    """node.run in its own thread, as main() starts it; stopped after the test."""
    stop = threading.Event()
    thread = threading.Thread(target=node.run, args=(stop,), daemon=True)
    thread.start()
    yield thread
    stop.set()
    thread.join(5.0)


def test_the_worker_survives_a_target_that_reaches_the_solver_not_finite(node, logged,
                                                                         worker):
    """What killed the thread (issue 20): a nan target in the solver. Past the callbacks'
    checks (request() takes anything), the solver refuses it and the worker goes on."""
    previews = len(node.previews_out.messages)
    node.request(("position", np.array([math.nan, 0.2, 0.3])))
    wait_for(lambda: verdict(node).startswith("PREVIEW refused"))
    assert_withdrawn(node, "PREVIEW refused: target x is not finite: nan")
    node.request(("pose", np.full((4, 4), math.inf)))
    wait_for(lambda: verdict(node).startswith("PREVIEW refused: target x is not finite: inf"))
    node.on_clicked_point(clicked(reachable_point()))
    wait_for(lambda: any(m.verdict != m.NO_ANSWER
                         for m in node.previews_out.messages[previews:]))
    assert worker.is_alive()
    assert verdict(node).startswith("PREVIEW reachable")
    assert [level for level, _, _ in logged] == ["warn", "warn"]


def test_a_solve_that_raises_is_logged_with_its_traceback_and_the_worker_goes_on(
        node, logged, worker, monkeypatch):
    solve = node.previewer.preview
    failures = []

    def fails_once(*args, **kwargs):
        if not failures:
            failures.append(1)
            raise TypeError("'NoneType' object is not iterable")
        return solve(*args, **kwargs)
    monkeypatch.setattr(node.previewer, "preview", fails_once)
    previews = len(node.previews_out.messages)
    node.on_clicked_point(clicked(reachable_point()))
    wait_for(lambda: verdict(node).startswith("PREVIEW failed"))
    assert_withdrawn(node, "PREVIEW failed: TypeError: 'NoneType' object is not iterable")
    ((level, period, text),) = logged
    assert (level, period) == ("error", preview.WARNING_PERIOD)
    assert "Traceback (most recent call last)" in text and "fails_once" in text
    # the only answer since: none, saying the solve failed
    assert [(m.verdict, m.text) for m in node.previews_out.messages[previews:]] == [
        (preview.Preview.NO_ANSWER, verdict(node)[len("PREVIEW "):])]
    node.on_clicked_point(clicked(reachable_point()))
    wait_for(lambda: any(m.verdict != m.NO_ANSWER
                         for m in node.previews_out.messages[previews:]))
    assert worker.is_alive() and verdict(node).startswith("PREVIEW reachable")


def preview_status(node):
    import diagnostic_updater
    return node.diagnose(diagnostic_updater.DiagnosticStatusWrapper())


def test_diagnostics_say_what_the_3d_view_says_and_a_dead_worker(node, logged):
    """The "Preview" status follows the verdict text: reachable (OK), refused (ERROR);
    a worker thread that stopped is an ERROR that names it (issue 20: it died silently)."""
    status = preview_status(node)
    assert status.level == severity.OK and status.message.startswith("PREVIEW reachable")
    node.on_clicked_point(clicked((math.nan, 0.2, 0.3)))
    status = preview_status(node)
    assert status.level == severity.ERROR
    assert status.message == verdict(node)
    assert status.message.startswith("PREVIEW refused")
    node.worker_alive = lambda: False
    status = preview_status(node)
    assert status.level == severity.ERROR and "solver thread stopped" in status.message


def test_diagnostics_before_a_target_and_while_a_joint_is_not_measured(arm_xml, preview_xml):  # noqa: E501
    made = make_node(arm_xml, preview_xml)
    assert preview_status(made).message == preview_markers.NO_TARGET_TEXT
    state = measured_state(made, MEASURED)
    index = state.name.index("wrist_yaw")
    del state.name[index], state.position[index]
    made.on_joint_state(state)
    status = preview_status(made)
    assert status.level == severity.ERROR
    assert status.message == "PREVIEW incomplete: wrist_yaw not measured"


def test_a_measured_pose_beyond_any_reading_is_not_solved_from(node, logged, worker):
    """Found by fuzz_topics.test: a joint state reading 1e300 rad made every distance of
    the next solve inf, and the worker logged a FloatingPointError's traceback. Now the
    preview waits, saying why, and solves again once the pose is one a joint can read."""
    state = measured_state(node, MEASURED)
    state.position[state.name.index("shoulder_elevation")] = 1e300
    node.on_joint_state(state)
    node.on_clicked_point(clicked(reachable_point()))
    status = preview_status(node)
    assert status.level == severity.ERROR
    assert status.message == ("PREVIEW no answer: shoulder_elevation beyond any reading "
                              "(more than 1e+06 rad)")
    assert not [c for c in logged if c[0] == "error"]
    previews = len(node.previews_out.messages)
    node.on_joint_state(measured_state(node, MEASURED))
    wait_for(lambda: any(m.verdict != m.NO_ANSWER
                         for m in node.previews_out.messages[previews:]))
    assert worker.is_alive() and verdict(node).startswith("PREVIEW reachable")
    assert not [c for c in logged if c[0] == "error"]


def test_points_in_a_frame_without_tf_are_dropped_with_a_throttled_line(node, logged):
    """A drag in a frame tf cannot transform sends dozens of poses a second: each is
    dropped, with one warning line per WARNING_PERIOD, not one per pose."""
    before = len(node.markers_out.messages)
    for _ in range(50):
        node.on_clicked_point(clicked((0.5, 0.1, 0.2), frame="camera_link"))
        feedback = dragged((0.5, 0.1, 0.2))
        feedback.header.frame_id = "camera_link"
        node.on_feedback(feedback)
    warned = [c for c in logged if "cannot be transformed" in c[2]]
    assert len(warned) == 100 and {c[1] for c in warned} == {preview.WARNING_PERIOD}
    assert len(node.markers_out.messages) == before and node.pending is None


def test_a_click_while_a_target_beyond_reach_is_searched_for_is_answered_instead(
        node, worker):
    """A target just beyond a joint limit takes seconds to search (DLS from every
    branch); a click that comes meanwhile gives it up (ik.Superseded): the click is the
    answer, and the older target's is never shown (the fuzz found a click unanswered
    after 25 s behind such searches on a loaded machine)."""
    previews = len(node.previews_out.messages)
    numbers = workspace.Section().key_numbers()
    q = np.zeros(6)
    q[1:5] = numbers.argmax_reach
    far = kinematics.forward(q, kinematics.load_dh_table())[:3, 3]
    far[:2] *= (numbers.max_horizontal_reach + 0.02) / math.hypot(far[0], far[1])
    node.request(("position", far))
    wait_for(lambda: node.pending is None)      # the worker took it: its search runs
    node.on_clicked_point(clicked(reachable_point()))
    wait_for(lambda: len(node.previews_out.messages) > previews)
    wait_for(lambda: node.pending is None and verdict(node).startswith("PREVIEW reachable"))
    answers = node.previews_out.messages[previews:]
    assert [m.verdict for m in answers] == [preview.Preview.REACHABLE], \
        [m.text for m in answers]
    assert worker.is_alive()

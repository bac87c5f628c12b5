"""The 3D warnings: which links turn red or amber, and what the text says; the
watchdog that draws a silent raptor_serial_node; the tool trace."""
import collections
import math

import pytest

from conftest import expand_xacro
from raptor_viz.display import health_markers, tracer
from raptor_viz.link import health, severity
from raptor_viz.model import joints, urdf_model

Report = collections.namedtuple("Report", "link_state last_frame_age name position flags")
JOINTS = joints.load().names
URDF = urdf_model.UrdfModel(expand_xacro())


def report(flags=None, link_state=health.LINK_OK, age=0.01):
    flags = flags or {}
    return Report(link_state, age, JOINTS, [0.1, -0.5, math.radians(125), 0.0, 0.0, 0.0, 0.05],
                  [flags.get(name, 0) for name in JOINTS])


def test_all_well_shows_nothing():
    assert health_markers.highlights(report(), URDF) == []


def test_an_out_of_limit_elbow_turns_the_forearm_red_and_says_why():
    (shown,) = health_markers.highlights(report({"elbow_pivot": health.FLAG_OUT_OF_LIMITS}), URDF)
    assert shown.link == "forearm" and shown.color == health_markers.RED
    assert shown.text == "elbow_pivot 125.0 deg: out of limits"


def test_a_jump_is_amber_and_a_frozen_jaw_names_millimetres():
    shown = health_markers.highlights(report({"wrist_yaw": health.FLAG_JUMP,
                                              "jaw": health.FLAG_FROZEN}), URDF)
    assert [(h.link, h.color) for h in shown] == [("wrist_yaw", health_markers.AMBER),
                                                  ("jaw_left", health_markers.RED)]
    assert "50.0 mm" in shown[1].text


def test_a_stale_link_colours_the_whole_arm_red_and_says_how_old():
    shown = health_markers.highlights(report(link_state=health.LINK_STALE, age=2.5), URDF)
    assert {h.link for h in shown} == {"base_link", "azimuth", "upper_arm", "forearm",
                                       "wrist_pitch", "wrist_yaw", "gripper", "jaw_left",
                                       "jaw_right"}
    assert shown[0].text == "STALE: pose is 2.5 s old"
    # ERROR in the severity table: the pose on screen is old, the arm may be elsewhere.
    assert all(h.color == health_markers.RED for h in shown)


def test_no_data_yet_colours_the_whole_arm_amber():
    shown = health_markers.highlights(report(link_state=health.LINK_NO_DATA, age=math.nan),
                                      URDF)
    assert len(shown) == 9 and shown[0].text == "NO DATA"
    assert all(h.color == severity.rgba(severity.WARN) for h in shown)


def test_the_trace_keeps_the_last_seconds_and_skips_standstill():
    trace = tracer.Trace(window_s=2.0, min_step_m=0.01)
    for i in range(50):
        trace.add(i * 0.1, (i * 0.02, 0.0, 0.0))
    assert len(trace.points()) == 21 and trace.points()[-1] == (0.98, 0.0, 0.0)
    assert not trace.add(5.0, (0.981, 0.0, 0.0))
    assert trace.points()[0][0] >= 0.6


# -- the watchdog ----------------------------------------------------------------------

STALE_COLOUR = severity.rgba(severity.of_link(health.LINK_STALE))


def test_reports_that_keep_coming_are_not_silence():
    watchdog = health_markers.HealthWatchdog()
    assert health_markers.HEALTH_TIMEOUT_S == 1.0
    assert watchdog.silent_for(100.0) is None                  # the start
    watchdog.on_report(report(), 100.2, stamp=100.19)
    assert watchdog.silent_for(101.1) is None                  # 0.9 s
    watchdog.on_report(report(), 101.15, stamp=101.1)
    assert watchdog.silent_for(102.1) is None


def test_silence_counts_from_the_last_arrival_not_from_the_stamp():
    watchdog = health_markers.HealthWatchdog()
    watchdog.on_report(report(), 50.0, stamp=49.95)
    # A sender whose clock is 30 s behind: later reports count from their arrival.
    watchdog.on_report(report(), 50.1, stamp=20.1)
    assert watchdog.silent_for(51.0) is None
    assert watchdog.silent_for(51.2) == pytest.approx(1.1)


def test_nothing_at_all_is_silence_after_the_timeout_from_the_start():
    watchdog = health_markers.HealthWatchdog()
    assert watchdog.silent_for(10.0) is None
    assert watchdog.silent_for(10.9) is None
    assert watchdog.silent_for(11.3) == pytest.approx(1.3)


def test_a_first_report_already_old_on_arrival_is_silence_from_its_stamp():
    """The latched last report of a node that died, delivered when the view connects."""
    watchdog = health_markers.HealthWatchdog()
    assert watchdog.on_report(report(), 200.0, stamp=180.0) == 180.0
    assert watchdog.silent_for(200.0) == pytest.approx(20.0)
    fresh = health_markers.HealthWatchdog()
    assert fresh.on_report(report(), 200.0, stamp=199.5) == 200.0    # within the timeout
    assert fresh.silent_for(200.0) is None
    unstamped = health_markers.HealthWatchdog()
    assert unstamped.on_report(report(), 200.0, stamp=None) == 200.0


def test_a_clock_that_goes_back_restarts_the_count():
    watchdog = health_markers.HealthWatchdog()
    watchdog.on_report(report(), 500.0, stamp=500.0)
    assert watchdog.silent_for(300.0) is None                 # a bag played again
    assert watchdog.silent_for(301.5) == pytest.approx(1.5)


def test_silence_draws_the_whole_arm_as_a_stale_link_with_how_long():
    shown = health_markers.watched_highlights(report(), 3.24, URDF)
    assert {h.link for h in shown} == set(health_markers.moving_links(URDF))
    assert all(h.color == STALE_COLOUR for h in shown)
    assert health_markers.silent_level() == severity.ERROR     # today's table
    assert shown[0].text == "NO HEALTH REPORT for 3.2 s: raptor_serial_node silent"
    assert all(h.text == "" for h in shown[1:])
    assert health_markers.watched_highlights(None, 42.4, URDF)[0].text.startswith(
        "NO HEALTH REPORT for 42 s")


def test_without_silence_the_report_is_drawn_as_it_says():
    flagged = report({"elbow_pivot": health.FLAG_OUT_OF_LIMITS})
    assert (health_markers.watched_highlights(flagged, None, URDF)
            == health_markers.highlights(flagged, URDF))
    assert health_markers.watched_highlights(report(), None, URDF) == []
    assert health_markers.watched_highlights(None, None, URDF) == []


def test_silence_follows_the_severity_table(monkeypatch):
    """The colour is taken from the table, not written down: change the table, and the
    silent arm changes with it."""
    monkeypatch.setitem(severity.LINK_LEVELS, health.LINK_STALE, severity.WARN)
    shown = health_markers.watched_highlights(report(), 2.0, URDF)
    assert all(h.color == severity.rgba(severity.WARN) for h in shown)


@pytest.mark.parametrize("pose", [
    {}, {"elbow_pivot": math.radians(130)},
    {"shoulder_elevation": math.radians(-80), "elbow_pivot": math.radians(-60)}])
def test_the_texts_sit_above_the_whole_arm_one_line_each(pose):
    """Issue 19: warning text was hidden behind the arm. Each text is above the arm's
    highest link, over its own link, and two texts never share a line."""
    flags = {"elbow_pivot": health.FLAG_OUT_OF_LIMITS,
             "wrist_yaw": health.FLAG_NOT_MEASURED | health.FLAG_NOT_FINITE}
    shown = health_markers.highlights(report(flags), URDF)
    anchors = health_markers.label_anchors(URDF, pose, shown)
    assert len(anchors) == 2
    top = max(z for _, _, z in health_markers.arm_origins(URDF, pose).values())
    assert all(z >= top + health_markers.LABEL_LIFT_M - health_markers.ANCHOR_STEP_M
               for _, _, z in anchors)
    assert abs(anchors[0][2] - anchors[1][2]) >= health_markers.LINE_SPACING_M - 0.05
    forearm = health_markers.arm_origins(URDF, pose)["forearm"]
    texts = [h for h in shown if h.text]
    index = [h.link for h in texts].index("forearm")
    assert anchors[index][:2] == pytest.approx(forearm[:2], abs=health_markers.ANCHOR_STEP_M)


def test_nothing_to_anchor_costs_no_kinematics():
    """raptor_health_markers asks for anchors some 30 times a second, nearly always with
    no text to place: that answer needs no link poses (issue 21: computing them anyway
    cost the node 7.4 % of a core at 500 frames/s, 1.0 % without)."""
    class NoPoses(object):
        links = URDF.links

        def link_poses(self, *_):
            raise AssertionError("link poses computed with no text to anchor")
    colour_only = [health_markers.Highlight("forearm", (1.0, 0.0, 0.0, 0.6), None,
                                            severity.ERROR)]
    assert health_markers.label_anchors(NoPoses(), {}, colour_only) == []
    assert health_markers.label_anchors(NoPoses(), {}, []) == []

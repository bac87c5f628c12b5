"""The 3D warnings: which links turn red or amber, and what the text says."""
import collections
import math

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


def test_the_overlay_uses_the_links_own_mesh_and_placement():
    visual = health_markers.link_visual(URDF, "forearm")
    assert visual.filename.endswith("/link-8.stl")
    assert visual.scale == (0.001, 0.001, 0.001)
    assert health_markers.link_visual(URDF, "tool0") is None


def test_the_trace_keeps_the_last_seconds_and_skips_standstill():
    trace = tracer.Trace(window_s=2.0, min_step_m=0.01)
    for i in range(50):
        trace.add(i * 0.1, (i * 0.02, 0.0, 0.0))
    assert len(trace.points()) == 21 and trace.points()[-1] == (0.98, 0.0, 0.0)
    assert not trace.add(5.0, (0.981, 0.0, 0.0))
    assert trace.points()[0][0] >= 0.6

"""The one rule for why something cannot be shown (raptor_viz.link.causes): the real
cause first, in the operator's words."""
import math

from raptor_viz.link import causes, health


def test_a_not_measured_joint_names_itself_its_cause_and_how_long():
    flags = health.FLAG_NOT_MEASURED | health.FLAG_NOT_FINITE
    assert causes.not_measured_text("wrist_yaw", flags, 12.3) == \
        "wrist_yaw not measured for 12 s: not a number"
    assert causes.not_measured_text("jaw", health.FLAG_NOT_MEASURED | health.FLAG_SENSOR_FAULT,
                                    2.54) == "jaw not measured for 2.5 s: sensor fault"
    assert causes.not_measured_text("jaw", health.FLAG_NOT_MEASURED, math.nan) == \
        "jaw not measured since start: no usable value"
    assert causes.not_measured(flags) and not causes.not_measured(health.FLAG_NOT_FINITE)


def test_silent_health_reports_are_blamed_before_the_link_and_the_node():
    text = causes.no_answer("clearance", "raptor_clearance", health_silent_for=3.0,
                            link_state=health.LINK_STALE, node_silent_for=3.0)
    assert text == "clearance unknown: no health report for 3.0 s (raptor_serial_node silent)"


def test_a_stale_link_is_blamed_not_the_node_that_gets_no_poses():
    """Issue 19: "no word from raptor_clearance" while the link was stale blamed a node
    that was running and simply got no poses."""
    text = causes.no_answer("clearance", "raptor_clearance", link_state=health.LINK_STALE,
                            pose_age=12.0, node_silent_for=12.0)
    assert text == "clearance unknown: no pose for 12 s (link stale)"
    assert causes.no_answer("clearance", link_state=health.LINK_NO_PORT) == \
        "clearance unknown: no pose (no port)"


def test_the_node_is_blamed_only_when_poses_arrive_and_it_is_silent():
    assert causes.no_answer("clearance", "raptor_clearance", node_silent_for=4.2) == \
        "clearance unknown: raptor_clearance silent for 4.2 s"


def test_joints_not_measured_make_the_figure_incomplete():
    assert causes.no_answer("preview", "raptor_preview", unmeasured=["wrist_yaw"]) == \
        "preview incomplete: wrist_yaw not measured"
    assert causes.no_answer("preview") is None

"""What the 3D view draws of a clearance (display/clearance_markers.py): the closest
points' line and distance always, the pair's bodies in the severity table's colours only
when it warns, the seabed plane only when it is checked."""
import collections

import numpy as np
import pytest

from raptor_viz.display import clearance_markers as cm
from raptor_viz.link import severity

Result = collections.namedtuple("Result", "distance pair point_a point_b level")
Shape = collections.namedtuple("Shape", "type dimensions pose")
PORCH = Shape("box", (1.26, 0.40, 0.04), np.eye(4))
FIXED = {"vehicle/porch": PORCH}


def kinds(items):
    return [type(item).__name__ for item in items]


def test_an_ok_pair_draws_nothing_no_permanent_label_at_rest():
    items = cm.drawing(Result(0.043, ("forearm", "wrist_yaw"), (0, 0, 0), (0, 0, 0.043),
                              severity.OK), FIXED, "seabed", None)
    assert items == []


def test_a_pair_within_its_warning_distance_gets_its_line_and_distance():
    items = cm.drawing(Result(0.043, ("forearm", "wrist_yaw"), (0, 0, 0), (0, 0, 0.043),
                              severity.WARN), FIXED, "seabed", None)
    line, label = items[:2]
    assert line.start == (0, 0, 0) and line.end == (0, 0, 0.043)
    assert label.text == "forearm - wrist_yaw: 43 mm"
    assert label.position[2] == pytest.approx(0.0215 + cm.TEXT_LIFT_M)
    assert label.color == severity.text_rgba(severity.WARN)


def test_the_distance_goes_above_the_arm_one_line_below_the_health_texts():
    """At a contact the line's middle is inside the arm: the text goes above the arm's
    highest link origin, where the health warnings' texts go, one of their lines lower."""
    from raptor_viz.display import health_markers
    contact = Result(0.0, ("forearm", "vehicle/porch"), (0.9, 0.1, 0.2), (0.9, 0.1, 0.2),
                     severity.ERROR)
    label = cm.drawing(contact, FIXED, "seabed", None, arm_top=0.6)[1]
    assert label.position[:2] == pytest.approx((0.9, 0.1))
    assert label.position[2] == pytest.approx(0.6 + cm.TEXT_LIFT_M)
    assert 0.1 < cm.TEXT_LIFT_M <= health_markers.LABEL_LIFT_M - health_markers.LINE_SPACING_M
    assert cm.TEXT_HEIGHT_M == health_markers.TEXT_HEIGHT_M
    # a line above the arm's origins keeps its text above the line
    high = contact._replace(point_a=(0.9, 0.1, 0.8), point_b=(0.9, 0.1, 0.8))
    assert cm.drawing(high, FIXED, "seabed", None, arm_top=0.6)[1].position[2] == \
        pytest.approx(0.8 + cm.TEXT_LIFT_M)


def test_a_warning_against_the_vehicle_colours_the_link_and_the_part_amber():
    items = cm.drawing(Result(0.04, ("jaw_left", "vehicle/porch"), (0, 0, 0), (0, 0, -0.04),
                              severity.WARN), FIXED, "seabed", None)
    assert kinds(items) == ["Line", "Label", "LinkBody", "FixedBody"]
    amber = severity.rgba(severity.WARN, cm.BODY_ALPHA)
    assert items[0].color == severity.rgba(severity.WARN)
    assert items[2] == cm.LinkBody("jaw_left", amber)
    assert items[3].name == "vehicle/porch" and items[3].color == amber
    assert items[3].type == "box" and items[3].dimensions == PORCH.dimensions


def test_a_self_contact_colours_both_links_red_and_says_how_deep():
    items = cm.drawing(Result(-0.0654, ("azimuth", "gripper"), (0, 0, 0), (0, 0, 0),
                              severity.ERROR), FIXED, "seabed", None)
    red = severity.rgba(severity.ERROR, cm.BODY_ALPHA)
    assert [i for i in items if isinstance(i, cm.LinkBody)] == [
        cm.LinkBody("azimuth", red), cm.LinkBody("gripper", red)]
    assert items[1].text == "azimuth - gripper: 65 mm overlap"


def test_the_seabed_is_a_translucent_plane_red_when_the_arm_is_in_it():
    calm = cm.drawing(Result(0.3, ("forearm", "wrist_yaw"), (0, 0, 0), (0, 0, 0.3),
                             severity.OK), FIXED, "seabed", 0.5)
    (plane,) = [i for i in calm if isinstance(i, cm.SeabedPlane)]
    assert plane.depth == 0.5 and plane.color == cm.SEABED_RGBA and plane.color[3] < 0.5
    hit = cm.drawing(Result(-0.047, ("jaw_right", "seabed"), (0, 0, -0.5), (0, 0, -0.5),
                            severity.ERROR), FIXED, "seabed", 0.5)
    (plane,) = [i for i in hit if isinstance(i, cm.SeabedPlane)]
    assert plane.color == severity.rgba(severity.ERROR, cm.BODY_ALPHA)
    assert [i.link for i in hit if isinstance(i, cm.LinkBody)] == ["jaw_right"]


def test_no_seabed_no_plane_and_no_pair_no_line():
    items = cm.drawing(Result(float("inf"), None, None, None, severity.OK), FIXED, "seabed",
                       None)
    assert items == []


@pytest.mark.parametrize("distance, text", [(0.0431, "43 mm"), (0.0, "contact"),
                                            (-0.0004, "contact"), (-0.012, "12 mm overlap"),
                                            (float("inf"), "no pair checked")])
def test_distances_are_said_in_millimetres_and_an_overlap_is_never_a_clearance(distance, text):
    assert cm.format_distance(distance) == text

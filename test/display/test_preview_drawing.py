"""What raptor_preview draws, as plain data (display/preview_markers.py): the preview arm
from robot_description_preview in its own palette, a flagged link in its severity's
colour, the verdict text above both arms, and drag handles in no warning colour. No ROS:
the messages are tested with the node (test/nodes/test_preview_markers.py)."""
import math
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

from raptor_viz.display import health_markers, preview_markers
from raptor_viz.link import severity
from raptor_viz.model import kinematics, urdf_model

MEASURED = [0.1, -0.5, 1.0, 0.3, 0.0, 0.2]


@pytest.fixture(scope="module")
def table():
    return kinematics.load_dh_table()


def palette(xml):
    return {m.get("name"): tuple(float(v) for v in m.find("color").get("rgba").split())
            for m in ElementTree.fromstring(xml).findall("material")}


def test_the_preview_arm_is_every_mesh_link_in_the_preview_palette(preview_xml, arm_xml):
    visuals = preview_markers.arm_visuals(preview_xml)
    urdf = urdf_model.UrdfModel(preview_xml)
    assert sorted(v.link for v in visuals) == sorted(health_markers.moving_links(urdf))
    preview_colours = set(palette(preview_xml).values())
    arm_colours = set(palette(arm_xml).values())
    assert {v.rgba for v in visuals} <= preview_colours
    assert not {v.rgba for v in visuals} & arm_colours
    for visual in visuals:
        assert visual.filename.startswith("package://raptor_viz/meshes/visual/")
        assert visual == preview_markers.ArmVisual(visual.link, *urdf.visual(visual.link),
                                                   rgba=visual.rgba)


def test_a_visual_without_a_colour_is_refused_naming_the_link(preview_xml):
    root = ElementTree.fromstring(preview_xml)
    for material in root.findall("material"):
        if material.get("name") == "raptor_orange":
            root.remove(material)
    links = [link.get("name") for link in root.findall("link")
             if link.find("visual/material[@name='raptor_orange']") is not None]
    assert links
    with pytest.raises(ValueError, match=r"robot_description_preview: link %s: " % links[0]):
        preview_markers.arm_visuals(ElementTree.tostring(root, encoding="unicode"))
    with pytest.raises(ValueError, match="robot_description_preview: not a URDF"):
        preview_markers.arm_visuals("<robot")
    with pytest.raises(ValueError, match="preview_param: no link with a mesh visual"):
        preview_markers.arm_visuals('<robot name="r"><link name="a"/></robot>',
                                    "preview_param")


def test_the_arm_is_drawn_translucent_in_its_palette_a_flagged_link_in_its_level(
        preview_xml):
    visuals = preview_markers.arm_visuals(preview_xml)
    flagged = {visuals[1].link: severity.WARN, visuals[2].link: severity.ERROR,
               visuals[3].link: severity.OK}
    drawn = preview_markers.arm_drawing(visuals, flagged)
    assert [(d.link, d.filename, d.xyz, d.rpy, d.scale) for d in drawn] == \
        [(v.link, v.filename, v.xyz, v.rpy, v.scale) for v in visuals]
    for visual, shown in zip(visuals, drawn):
        level = flagged.get(visual.link, severity.OK)
        expected = visual.rgba[:3] + (preview_markers.ARM_ALPHA,) if level == severity.OK \
            else severity.rgba(level, preview_markers.ARM_ALPHA)
        assert shown.rgba == pytest.approx(expected), visual.link
    assert drawn[1].rgba[:3] == pytest.approx(severity.rgba(severity.WARN)[:3])
    assert drawn[2].rgba[:3] == pytest.approx(severity.rgba(severity.ERROR)[:3])
    assert 0.0 < preview_markers.ARM_ALPHA < 1.0      # the measured arm shows through


def test_the_verdict_is_in_the_preview_colour_unless_something_is_flagged():
    assert preview_markers.level_rgba(severity.OK) == preview_markers.PREVIEW_RGBA
    for level in (severity.WARN, severity.ERROR):
        assert preview_markers.level_rgba(level) == severity.rgba(level, 0.95)


def test_a_verdict_text_goes_above_both_arms_and_the_target(table):
    """At a target below the arm the text still stands above the arm, where neither the
    measured nor the preview arm can hide it; above a high target, over the target."""
    high_arm = [0.0, -1.2, 0.3, 0.0, 0.0, 0.0]
    top = max(kinematics.forward_frames(np.array(q), table)[:, 2, 3].max()
              for q in (MEASURED, high_arm))
    low = preview_markers.text_anchor((0.9, 0.1, -0.4), [MEASURED, high_arm], table)
    assert low[:2] == pytest.approx((0.9, 0.1))
    assert low[2] == pytest.approx(top + preview_markers.TEXT_LIFT_M)
    high = preview_markers.text_anchor((0.9, 0.1, top + 1.0), [MEASURED], table)
    assert high[2] == pytest.approx(top + 1.0 + preview_markers.TEXT_LIFT_M)
    assert preview_markers.TEXT_LIFT_M >= 0.05


def test_a_text_without_a_target_stands_over_the_measured_jaws_above_the_arm(table):
    tool0 = kinematics.forward(np.array(MEASURED), table)[:3, 3]
    top = kinematics.forward_frames(np.array(MEASURED), table)[:, 2, 3].max()
    anchor = preview_markers.anchor_over_jaws(MEASURED, table)
    assert anchor[:2] == pytest.approx(tuple(tool0[:2]), abs=1e-9)
    assert anchor[2] == pytest.approx(max(top, tool0[2]) + preview_markers.TEXT_LIFT_M)
    # before the first measured pose: over base_link's origin
    assert preview_markers.anchor_over_jaws(None, table) == \
        pytest.approx((0.0, 0.0, preview_markers.TEXT_LIFT_M))


def test_the_drag_handles_are_six_in_no_warning_colour():
    """rviz draws a control's default handles in red, green and blue; red means ERROR on
    this display, so every handle has its own colour, far from red and amber."""
    handles = preview_markers.handles()
    assert [h.name for h in handles] == ["rotate_x", "move_x", "rotate_z", "move_z",
                                         "rotate_y", "move_y"]
    assert [h.kind for h in handles] == [preview_markers.ROTATE, preview_markers.MOVE] * 3
    warnings = [np.array(severity.RGB[level]) for level in (severity.WARN, severity.ERROR)]
    for handle in handles:
        rgb = np.array(handle.rgba[:3])
        assert min(np.linalg.norm(rgb - w) for w in warnings) > 0.4, handle.name
        assert handle.rgba[3] > 0.5


@pytest.mark.parametrize("axis, unit", [("x", (1, 0, 0)), ("y", (0, 1, 0)), ("z", (0, 0, 1))])
def test_each_handle_turns_the_controls_x_axis_onto_its_own(axis, unit):
    """rviz moves and turns a control along its own x axis: the orientation named for
    an axis of tool0 must carry x onto that axis (up to its sign)."""
    (orientation,) = {h.orientation for h in preview_markers.handles()
                      if h.name.endswith("_" + axis)}
    assert np.linalg.norm(orientation) == pytest.approx(1.0)
    x, y, z, w = orientation
    # the first column of the rotation matrix: where the control's x axis points
    turned_x = (1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w))
    assert abs(np.dot(turned_x, unit)) == pytest.approx(1.0)


def test_the_rotate_ring_lies_about_the_controls_x_axis_between_its_radii():
    points = np.array(preview_markers.ring_triangles(), dtype=float)
    assert points.shape == (6 * preview_markers.RING_SEGMENTS, 3)     # two triangles each
    inner, outer = (preview_markers.MARKER_SCALE_M * r for r in preview_markers.RING_RADII)
    radii = np.hypot(points[:, 1], points[:, 2])
    assert np.all(points[:, 0] == 0.0)
    assert radii.min() == pytest.approx(inner) and radii.max() == pytest.approx(outer)
    angles = np.unique(np.round(np.arctan2(points[:, 2], points[:, 1]), 9))
    assert len(angles) == preview_markers.RING_SEGMENTS        # a whole turn, no gap
    assert np.diff(angles) == pytest.approx(2 * math.pi / preview_markers.RING_SEGMENTS)


def test_the_move_arrows_point_out_both_ways_beyond_the_ring():
    arrows = preview_markers.arrow_segments()
    assert len(arrows) == 2
    outer = preview_markers.MARKER_SCALE_M * preview_markers.RING_RADII[1]
    for (start, end), sign in zip(arrows, (1, -1)):
        assert start[1:] == end[1:] == (0, 0)
        assert outer < sign * start[0] < sign * end[0]

"""What raptor_preview (nodes/preview.py) gives rviz to draw on raptor/preview/markers:
before the first target only the "no target yet" text (no arm, no preview joint state:
nothing over the measured arm); after a target with a solution the preview arm as mesh
markers in its preview/ frames, in robot_description_preview's palette, a flagged link in
its severity's colour; without a solution no arm. Driven without a master."""
import math

import numpy as np
import pytest
from geometry_msgs.msg import Pose
from sensor_msgs.msg import JointState
from visualization_msgs.msg import InteractiveMarkerControl, Marker

from raptor_viz.display import health_markers, joint_names, preview_markers
from raptor_viz.link import severity
from raptor_viz.model import joints, kinematics, urdf_model
from raptor_viz.nodes import preview
from raptor_viz.reach import ik, preview as preview_module

pytestmark = pytest.mark.usefixtures("ros_wall_clock")

MEASURED = [0.1, -0.5, 1.0, 0.3, 0.0, 0.2]
TARGET_Q = np.array([0.3, -0.6, 1.2, 0.4, 0.2, 0.0])
JAW = 0.05


class Recorder(object):
    def __init__(self):
        self.messages = []

    def publish(self, message):
        self.messages.append(message)


class Clock(object):
    """The node's wall clock, moved by the test: FOLLOW_HZ throttling is deterministic."""

    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def make_node(arm_xml, preview_xml):
    urdf = urdf_model.UrdfModel(arm_xml)
    known = [j.name for j in urdf.movable_joints()]
    solver = ik.Solver()
    previewer = preview_module.Previewer(solver, health_markers.joint_child_links(urdf))
    registry = joints.load()
    jaw = [n for n in registry.names if n not in kinematics.ARM_JOINTS and n in urdf.joints][0]
    recorders = [Recorder() for _ in range(4)]
    clock = Clock()

    def no_tf(target, source):
        raise LookupError("no tf in this test")
    node = preview.PreviewNode(previewer, np.zeros((3, 2)), joint_names.JointNames(known),
                               *recorders, server=None, lookup=no_tf,
                               visuals=preview_markers.arm_visuals(preview_xml), jaw=jaw,
                               wall=clock)
    node.clock = clock
    node.joints_out, node.previews_out, node.markers_out, _ = recorders
    return node


def measured_state(node, q=MEASURED):
    return JointState(name=list(kinematics.ARM_JOINTS) + [node.jaw],
                      position=list(q) + [JAW])


def arm_markers(array):
    return [m for m in array.markers if m.ns == preview_markers.ARM_NS]


def test_before_a_target_only_the_no_target_text_and_no_preview_arm(arm_xml, preview_xml):
    node = make_node(arm_xml, preview_xml)
    for step in range(5):
        node.on_joint_state(measured_state(node))
        node.clock.now += 1.0
    node.repeat()
    assert node.joints_out.messages == []     # no preview/ frames on tf: nothing to draw
    assert len(node.markers_out.messages) == 5
    for array in node.markers_out.messages:
        kinds = [(m.action, m.type, m.ns) for m in array.markers]
        assert kinds == [(Marker.DELETEALL, 0, ""),
                         (Marker.ADD, Marker.TEXT_VIEW_FACING, preview_markers.VERDICT_NS)]
        assert array.markers[1].text == preview_markers.NO_TARGET_TEXT
        assert array.markers[0].header.frame_id == "base_link"   # applied in order by rviz
    # the text stands over the measured jaws, above the whole arm (never behind it)
    table = kinematics.load_dh_table()
    tool0 = kinematics.forward(np.array(MEASURED), table)[:3, 3]
    origins = kinematics.forward_frames(np.array(MEASURED), table)[:, :3, 3]
    position = node.markers_out.messages[-1].markers[1].pose.position
    np.testing.assert_allclose([position.x, position.y], tool0[:2], atol=1e-9)
    assert position.z == pytest.approx(origins[:, 2].max() + preview_markers.TEXT_LIFT_M)
    assert preview_markers.TEXT_LIFT_M >= 0.05


def solve_click(node, q_target, q_measured=MEASURED):
    node.on_joint_state(measured_state(node, q_measured))
    node.request(("position", kinematics.forward(np.asarray(q_target),
                                                 kinematics.load_dh_table())[:3, 3]))
    target, measured = node.next_target(stop=type("Never", (), {"is_set": lambda s: False})())
    return node.solve(target[0], target[1], *measured)


def test_a_solution_draws_the_preview_arm_in_its_frames_and_palette(arm_xml, preview_xml):
    node = make_node(arm_xml, preview_xml)
    result = solve_click(node, TARGET_Q)
    assert result.has_solution and not result.link_levels
    array = node.markers_out.messages[-1]
    arm = arm_markers(array)
    visuals = preview_markers.arm_visuals(preview_xml)
    assert len(arm) == len(visuals)
    for marker, visual in zip(arm, visuals):
        assert marker.type == Marker.MESH_RESOURCE and marker.action == Marker.ADD
        assert marker.header.frame_id == "preview/" + visual.link and marker.frame_locked
        assert marker.mesh_resource == visual.filename
        assert (marker.scale.x, marker.scale.y, marker.scale.z) == visual.scale
        assert (marker.pose.position.x, marker.pose.position.y,
                marker.pose.position.z) == visual.xyz
        colour = (marker.color.r, marker.color.g, marker.color.b, marker.color.a)
        assert colour == pytest.approx(visual.rgba[:3] + (preview_markers.ARM_ALPHA,))
    assert len({m.id for m in arm}) == len(arm)
    # and the preview arm goes to tf at the solution
    (state,) = node.joints_out.messages
    np.testing.assert_allclose(state.position[:6], result.solution, atol=1e-12)
    # no more "no target yet" once a target was given
    node.clock.now += 10.0
    node.on_joint_state(measured_state(node))
    assert node.markers_out.messages[-1] is array


def test_a_flagged_link_is_drawn_in_its_severity_colour(arm_xml, preview_xml):
    node = make_node(arm_xml, preview_xml)
    limits = joints.load()["elbow_pivot"]
    q = np.array(MEASURED)
    q[2] = limits.upper - math.radians(1.0)      # near its limit: amber
    result = solve_click(node, q, q)         # the arm is there: the nearest solution
    flagged = {link: level for link, level in result.link_levels.items()}
    assert flagged and severity.WARN in flagged.values(), result.text
    arm = {m.header.frame_id[len("preview/"):]: m for m in
           arm_markers(node.markers_out.messages[-1])}
    for link, marker in arm.items():
        colour = (marker.color.r, marker.color.g, marker.color.b, marker.color.a)
        if link in flagged:
            assert colour == pytest.approx(severity.rgba(flagged[link], preview_markers.ARM_ALPHA))
        else:
            assert colour[:3] != pytest.approx(severity.rgba(severity.WARN)[:3])
    assert set(flagged) & set(arm)


def test_without_a_solution_no_arm_is_drawn_and_tf_is_not_moved(arm_xml, preview_xml):
    node = make_node(arm_xml, preview_xml)
    solve_click(node, TARGET_Q)
    states = len(node.joints_out.messages)
    node.request(("position", np.array([5.0, 0.0, 0.0])))
    target, measured = node.next_target(stop=type("Never", (), {"is_set": lambda s: False})())
    result = node.solve(target[0], target[1], *measured)
    assert not result.has_solution
    array = node.markers_out.messages[-1]
    assert array.markers[0].action == Marker.DELETEALL      # the last solution's arm goes
    assert array.markers[0].header.frame_id == "base_link"
    assert arm_markers(array) == []
    (text,) = [m for m in array.markers if m.ns == preview_markers.VERDICT_NS]
    assert text.text.startswith("PREVIEW out of reach by")
    assert len(node.joints_out.messages) == states


def test_a_joint_not_measured_withdraws_the_preview_and_says_which(arm_xml, preview_xml):
    """Per-joint validity: raptor_serial_node leaves wrist_yaw out. The preview must
    not solve from a pose it is not part of: the arm is withdrawn, the text names the
    joint, targets wait, and the standing one is solved again once it is measured."""
    node = make_node(arm_xml, preview_xml)
    result = solve_click(node, TARGET_Q)
    assert result.has_solution
    partial = measured_state(node)
    index = partial.name.index("wrist_yaw")
    del partial.name[index], partial.position[index]
    node.on_joint_state(partial)
    array = node.markers_out.messages[-1]
    assert [(m.action, m.ns) for m in array.markers] == [(Marker.DELETEALL, ""),
                                                         (Marker.ADD, preview_markers.VERDICT_NS)]
    assert array.markers[1].text == "PREVIEW incomplete: wrist_yaw not measured"
    node.repeat()
    assert len(node.joints_out.messages) == 1          # no more repeats of the old solution
    never = type("Never", (), {"is_set": lambda s: False})()
    stop_soon = type("Soon", (), {"calls": 0, "is_set": lambda s: setattr(
        s, "calls", s.calls + 1) or s.calls > 2})()
    assert node.next_target(stop_soon) is None          # nothing is solved meanwhile
    node.on_joint_state(measured_state(node))
    target, measured = node.next_target(never)          # the standing target, anew
    assert target[0] == "position"


def test_the_drag_handles_are_drawn_in_no_warning_colour():
    """rviz draws a control's default handles in red, green and blue; red means ERROR on
    this display, so every handle comes with its own markers, far from red and amber."""
    marker = preview.six_dof_marker(Pose())
    handles = [c for c in marker.controls if c.name]
    assert len(handles) == 6
    warnings = [np.array(severity.RGB[level]) for level in (severity.WARN, severity.ERROR)]
    for control in handles:
        assert control.markers, "%s would get rviz's default handle" % control.name
        for shape in control.markers:
            rgb = np.array([shape.color.r, shape.color.g, shape.color.b])
            assert min(np.linalg.norm(rgb - w) for w in warnings) > 0.4, control.name
            assert shape.color.a > 0.5 and shape.points, control.name


def test_each_drag_handle_is_its_control_kind_and_shape_as_drawn():
    """The messages carry display.preview_markers' handles: a ring of triangles turns
    about the axis, two arrows move along it, each in its handle's orientation."""
    marker = preview.six_dof_marker(Pose())
    controls = [c for c in marker.controls if c.name]
    handles = preview_markers.handles()
    assert [c.name for c in controls] == [h.name for h in handles]
    for control, handle in zip(controls, handles):
        orientation = (control.orientation.x, control.orientation.y, control.orientation.z,
                       control.orientation.w)
        assert orientation == handle.orientation
        shapes = [(m.type, len(m.points)) for m in control.markers]
        if handle.kind == preview_markers.ROTATE:
            assert control.interaction_mode == InteractiveMarkerControl.ROTATE_AXIS
            assert shapes == [(Marker.TRIANGLE_LIST, len(preview_markers.ring_triangles()))]
        else:
            assert control.interaction_mode == InteractiveMarkerControl.MOVE_AXIS
            assert shapes == [(Marker.ARROW, 2), (Marker.ARROW, 2)]
        for shape in control.markers:
            assert (shape.pose.orientation.x, shape.pose.orientation.y,
                    shape.pose.orientation.z, shape.pose.orientation.w) == handle.orientation
            assert (shape.color.r, shape.color.g, shape.color.b, shape.color.a) == \
                pytest.approx(handle.rgba)
    (body,) = [c for c in marker.controls if not c.name]
    assert body.always_visible and body.markers[0].type == Marker.SPHERE

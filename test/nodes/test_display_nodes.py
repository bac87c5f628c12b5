"""The other nodes' logic without a master: raptor_state_publisher, raptor_health_markers,
raptor_tracer, raptor_camera and raptor_sim_publisher, each driven with recording
publishers."""
import math

import diagnostic_updater

import numpy as np
import pytest
import rospy
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import JointState
from visualization_msgs.msg import Marker

from conftest import expand_xacro
from raptor_viz.display import health_markers as display_markers, joint_names
from raptor_viz.link import health, severity
from raptor_viz.model import joint_transforms, joints, urdf_model
from raptor_viz.nodes import camera, health_markers, sim_publisher, state_publisher, tracer
from raptor_viz.msg import ArmHealth

URDF = urdf_model.UrdfModel(expand_xacro())
REGISTRY = joints.load()
URDF_MOVING_LINKS = [name for name, element in URDF.link_elements.items()
                     if element.find("visual/geometry/mesh") is not None]


pytestmark = pytest.mark.usefixtures("ros_wall_clock")


class Recorder(list):
    def publish(self, message):
        self.append(message)

    def sendTransform(self, transforms):   # tf2_ros.StaticTransformBroadcaster's call
        self.append(transforms)


def joint_state(stamp, **values):
    message = JointState(name=list(values), position=list(values.values()))
    message.header.stamp = rospy.Time.from_sec(stamp)
    message._connection_header = {"callerid": "/raptor_serial_node"}
    return message


@pytest.fixture
def publisher():
    tf, static = Recorder(), Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(URDF), tf, static,
                                          lambda: rospy.Time.from_sec(1.0))
    return node, tf, static


def test_fixed_joints_go_once_to_tf_static(publisher):
    node, tf, static = publisher
    (sent,) = static
    assert {t.child_frame_id for t in sent} >= {"tool0"} and not tf


def test_every_joint_state_is_one_tf_message_with_its_own_stamp(publisher):
    node, tf, _ = publisher
    node.on_joint_state(joint_state(5.0, elbow_pivot=0.3))
    node.on_joint_state(joint_state(5.01, elbow_pivot=0.31))
    assert [m.transforms[0].header.stamp.to_sec() for m in tf] == pytest.approx([5.0, 5.01])
    assert tf[0].transforms[0].child_frame_id == URDF.joints["elbow_pivot"].child


def test_unstamped_repeated_or_mismatched_joint_states_give_no_tf(publisher):
    node, tf, _ = publisher
    node.on_joint_state(joint_state(0.0, elbow_pivot=0.3))               # no stamp
    bad = joint_state(6.0, elbow_pivot=0.3)
    bad.position = [0.3, 0.4]                                            # 1 name, 2 values
    node.on_joint_state(bad)
    node.on_joint_state(joint_state(7.0, elbow_pivot=0.3))
    node.on_joint_state(joint_state(7.0, elbow_pivot=0.4))               # same stamp
    assert len(tf) == 1


def test_a_joint_never_given_a_finite_value_gets_no_transform(publisher):
    node, tf, _ = publisher
    node.on_joint_state(joint_state(8.0, elbow_pivot=math.nan, wrist_pitch=0.1))
    (message,) = tf
    assert [t.child_frame_id for t in message.transforms] == [URDF.joints["wrist_pitch"].child]


def child_angles(message):
    """child frame -> the rotation's angle (rad) of each transform of a TFMessage."""
    return {t.child_frame_id: 2 * math.atan2(math.hypot(t.transform.rotation.x,
                                                        t.transform.rotation.y,
                                                        t.transform.rotation.z),
                                             t.transform.rotation.w)
            for t in message.transforms}


def test_a_joint_left_out_is_held_at_its_last_value_and_said_to_be(publisher):
    """Per-joint validity: raptor_serial_node leaves a not-measured joint out; its links
    stay where the last valid value put them, at the new stamp, and "Held joints" is
    ERROR with the joint and how long."""
    node, tf, _ = publisher
    node.on_joint_state(joint_state(8.0, elbow_pivot=0.3, wrist_pitch=0.1))
    node.on_joint_state(joint_state(8.5, wrist_pitch=0.2))                  # elbow left out
    node.on_joint_state(joint_state(9.0, elbow_pivot=math.nan, wrist_pitch=0.25))  # or NaN
    held = tf[-1]
    forearm, wrist = URDF.joints["elbow_pivot"].child, URDF.joints["wrist_pitch"].child
    assert {t.header.stamp.to_sec() for t in held.transforms} == {9.0}
    assert child_angles(held)[forearm] == pytest.approx(
        child_angles(tf[0])[forearm], abs=1e-9)                           # the last 0.3
    assert child_angles(held)[wrist] != pytest.approx(child_angles(tf[0])[wrist])
    assert node.held_joints() == [("elbow_pivot", pytest.approx(1.0))]
    status = node.diagnose_held(diagnostic_updater.DiagnosticStatusWrapper())
    assert status.level == severity.ERROR and "elbow_pivot for 1.0 s" in status.message
    node.on_joint_state(joint_state(9.5, elbow_pivot=0.4, wrist_pitch=0.3))
    assert node.held_joints() == []
    assert node.diagnose_held(diagnostic_updater.DiagnosticStatusWrapper()).level == \
        severity.OK


def test_unknown_joint_names_are_warned_about_once_and_mapped_ones_move_the_arm(
        publisher, monkeypatch):
    logged = []
    monkeypatch.setattr(rospy, "logwarn", logged.append)
    node, tf, _ = publisher
    for i in range(20):
        node.on_joint_state(joint_state(10.0 + i * 0.01, joint0=0.3, elbow_pivot=0.1))
    (warning,) = logged
    assert warning == ("joint state from /raptor_serial_node names joint0, which is not in "
                       "the URDF: ignored (map it with ~name_map, e.g. "
                       "{joint0: shoulder_azimuth})")
    assert [t.child_frame_id for t in tf[-1].transforms] == [URDF.joints["elbow_pivot"].child]
    stat = node.diagnose_names(diagnostic_updater.DiagnosticStatusWrapper())
    assert stat.level == severity.WARN and "joint0 (from /raptor_serial_node)" in stat.message

    tree = joint_transforms.JointTransforms(URDF)
    known = tree.moving_joint_names
    names = joint_names.JointNames(known, joint_names.parse_name_map(
        {"joint0": "shoulder_azimuth", "joint2": "elbow_pivot"}, known))
    mapped_tf = Recorder()
    mapped = state_publisher.StatePublisher(tree, mapped_tf, Recorder(),
                                            lambda: rospy.Time.from_sec(1.0), names)
    mapped.on_joint_state(joint_state(11.0, joint0=0.3, joint2=0.1))
    assert ({t.child_frame_id for t in mapped_tf[0].transforms}
            == {URDF.joints["shoulder_azimuth"].child, URDF.joints["elbow_pivot"].child})
    assert len(logged) == 1                                              # nothing new
    stat = mapped.diagnose_names(diagnostic_updater.DiagnosticStatusWrapper())
    assert stat.level == severity.OK
    assert {kv.value for kv in stat.values} == {"joint0 -> shoulder_azimuth, "
                                                "joint2 -> elbow_pivot"}


def frames(transforms):
    """{(parent, child)} of a list of TransformStamped."""
    return {(t.header.frame_id, t.child_frame_id) for t in transforms}


def pose(transform):
    t, r = transform.transform.translation, transform.transform.rotation
    return (t.x, t.y, t.z, r.x, r.y, r.z, r.w)


ALL_JOINTS = {name: 0.1 * (i + 1) for i, name in enumerate(REGISTRY.names)}


def prefixed_publisher(urdf=URDF, frame_prefix="command/"):
    tf, static = Recorder(), Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(urdf), tf, static,
                                          lambda: rospy.Time.from_sec(1.0),
                                          frame_prefix=frame_prefix)
    return node, tf, static


def test_without_a_frame_prefix_the_frames_are_the_urdf_links_and_nothing_more(publisher):
    node, tf, static = publisher
    tree = joint_transforms.JointTransforms(URDF)
    (sent,) = static
    assert frames(sent) == {(t.parent, t.child) for t in tree.static}
    node.on_joint_state(joint_state(12.0, **ALL_JOINTS))
    moving, _ = tree.moving(ALL_JOINTS)
    assert frames(tf[0].transforms) == {(t.parent, t.child) for t in moving}


def test_a_frame_prefix_names_every_frame_and_hangs_the_copy_from_the_root(publisher):
    measured, measured_tf, measured_static = publisher
    ghost, ghost_tf, ghost_static = prefixed_publisher()
    assert ghost.prefix == "command/"
    measured.on_joint_state(joint_state(13.0, **ALL_JOINTS))
    ghost.on_joint_state(joint_state(13.0, **ALL_JOINTS))

    # The moving joints: the same transforms at the same stamp, every frame prefixed.
    (moved,), (ghost_moved,) = measured_tf, ghost_tf
    assert frames(ghost_moved.transforms) == {("command/" + parent, "command/" + child)
                                              for parent, child in frames(moved.transforms)}
    assert ([pose(t) for t in ghost_moved.transforms]
            == [pose(t) for t in moved.transforms])
    assert all(t.header.stamp.to_sec() == 13.0 for t in ghost_moved.transforms)

    # The fixed joints, prefixed, and one identity from the real root to the copy's.
    (fixed,), (ghost_fixed,) = measured_static, ghost_static
    assert URDF.root == "base_link"
    assert frames(ghost_fixed) == ({("command/" + parent, "command/" + child)
                                    for parent, child in frames(fixed)}
                                   | {("base_link", "command/base_link")})
    (anchor,) = [t for t in ghost_fixed if t.header.frame_id == "base_link"]
    assert pose(anchor) == (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    # Only the anchor names a frame of the measured arm, and only as its parent.
    unprefixed = [name for t in ghost_fixed + ghost_moved.transforms
                  for name in (t.header.frame_id, t.child_frame_id)
                  if not name.startswith("command/")]
    assert unprefixed == ["base_link"]


@pytest.mark.parametrize("given", ["command", "command/", "/command/", " command/ "])
def test_the_frame_prefix_may_be_given_with_or_without_its_slash(given):
    node, tf, static = prefixed_publisher(frame_prefix=given)
    node.on_joint_state(joint_state(14.0, elbow_pivot=0.3))
    assert node.prefix == "command/"
    assert tf[0].transforms[0].child_frame_id == "command/" + URDF.joints["elbow_pivot"].child
    assert ("base_link", "command/base_link") in frames(static[0])


@pytest.mark.parametrize("given", ["", None, "/"])
def test_an_empty_frame_prefix_changes_nothing(given):
    node, tf, static = prefixed_publisher(frame_prefix=given)
    assert node.prefix == ""
    assert frames(static[0]) == {(t.parent, t.child)
                                 for t in joint_transforms.JointTransforms(URDF).static}


def test_on_a_mounted_arm_the_copy_hangs_from_the_mount_s_parent():
    mounted = urdf_model.UrdfModel(expand_xacro(parent="rov_frame", mount_xyz="0.1 0 -0.2"))
    assert mounted.root == "rov_frame"
    node, tf, static = prefixed_publisher(mounted)
    (sent,) = static
    assert {("rov_frame", "command/rov_frame"),
            ("command/rov_frame", "command/base_link")} <= frames(sent)
    assert [t.header.frame_id for t in sent if not t.header.frame_id.startswith("command/")
            ] == ["rov_frame"]


def health_report(link_state=health.LINK_OK, stamp=0.0, **flags):
    report = ArmHealth(link_state=link_state, last_frame_age=0.01, name=list(REGISTRY.names),
                       position=[0.0] * len(REGISTRY),
                       flags=[flags.get(n, 0) for n in REGISTRY.names])
    report.header.stamp = rospy.Time.from_sec(stamp)
    return report


def test_raptor_watch_named_silent_forces_the_markers_status_at_once():
    """The "Markers" status names a silent raptor_watch at the check that finds it, not
    at its next 0.5 s period (CI44: 1.96 s on /diagnostics against the 2 s promise)."""
    from raptor_viz.display import liveness
    wall = [100.0]
    settings = liveness.load()
    watcher = liveness.Liveness(settings, ["raptor_watch"], wall=lambda: wall[0],
                                others=False)
    forced = []
    node = health_markers.HealthMarkers(URDF, Recorder(), watcher=watcher,
                                        on_change=lambda: forced.append(wall[0]))
    watcher.on_status("raptor_watch: Parts", 0, "ok")
    node.check(1.0)
    wall[0] += settings.silent_after_s - 0.1
    node.check(1.1)
    assert forced == []
    wall[0] += 0.2
    node.check(1.2)
    node.check(1.3)
    assert forced == [wall[0]]                         # once, when it fell silent
    watcher.on_status("raptor_watch: Parts", 0, "ok")
    node.check(1.4)
    assert len(forced) == 2                            # and when it reports again
    status = node.diagnose(diagnostic_updater.DiagnosticStatusWrapper())
    assert "raptor_watch" not in status.message


def test_health_markers_are_published_on_a_change_only():
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    node.on_health(health_report(elbow_pivot=health.FLAG_FROZEN), 1.0)
    node.on_health(health_report(elbow_pivot=health.FLAG_FROZEN), 1.1)
    node.check(1.15)
    assert len(out) == 1
    mesh, text = out[0].markers[1:]
    assert mesh.header.frame_id == "forearm" and mesh.frame_locked
    assert (mesh.color.r, mesh.color.g, mesh.color.b) == pytest.approx(severity.RGB[severity.ERROR])
    assert "frozen" in text.text
    node.on_health(health_report(), 1.2)
    assert len(out) == 2 and len(out[1].markers) == 1                    # DELETEALL only
    # framed, so that rviz applies it in order with the markers after it
    assert all(a.markers[0].action == Marker.DELETEALL and
               a.markers[0].header.frame_id == "base_link" for a in out)


def test_health_markers_draw_a_not_measured_joint_s_links_see_through_with_the_cause():
    """wrist_yaw NaN: every link it moves (wrist_yaw, gripper, both jaws) in the
    not-measured style, one text naming the joint, cause and time; the rest not drawn."""
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    report = health_report(wrist_yaw=health.FLAG_NOT_MEASURED | health.FLAG_NOT_FINITE)
    report.measured_age = [0.0, 0.0, 0.0, 0.0, 12.3, 0.0, 0.0]
    node.on_health(report, 1.0)
    links, colours, texts = stale_arm(out[-1])
    assert links == {"wrist_yaw", "gripper", "jaw_left", "jaw_right"}
    assert colours == {display_markers.UNMEASURED}
    assert texts == ["wrist_yaw not measured for 12 s: not a number"]
    assert display_markers.UNMEASURED[3] < severity.rgba(severity.ERROR)[3]


def stale_arm(markers):
    """(links drawn, their colours, the texts) of a MarkerArray."""
    meshes = [m for m in markers.markers if m.type == m.MESH_RESOURCE]
    texts = [m.text for m in markers.markers if m.type == m.TEXT_VIEW_FACING]
    colours = {(m.color.r, m.color.g, m.color.b, m.color.a) for m in meshes}
    return {m.header.frame_id for m in meshes}, colours, texts


def test_health_markers_draw_a_silent_serial_node_as_a_stale_link():
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    for i in range(10):                                                  # 10 Hz, healthy
        node.on_health(health_report(stamp=100.0 + i * 0.1), 100.0 + i * 0.1)
        node.check(100.05 + i * 0.1)
    assert len(out) == 1 and len(out[0].markers) == 1                    # nothing drawn
    node.check(101.85)                                                   # 0.95 s: not yet
    assert len(out) == 1
    node.check(102.1)                                                    # 1.2 s: silent
    links, colours, texts = stale_arm(out[-1])
    assert links == set(URDF_MOVING_LINKS)
    (colour,) = colours
    assert colour == pytest.approx(severity.rgba(severity.of_link(health.LINK_STALE)))
    assert texts == ["NO HEALTH REPORT for 1.2 s: raptor_serial_node silent"]
    node.check(102.12)                                                   # same text: no new
    count = len(out)
    node.check(102.5)
    assert len(out) == count + 1 and stale_arm(out[-1])[2][0].startswith(
        "NO HEALTH REPORT for 1.6 s")
    node.on_health(health_report(stamp=102.6), 102.6)                    # reports again
    assert len(out[-1].markers) == 1


def test_health_markers_treat_an_old_latched_report_as_silence():
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    node.on_health(health_report(stamp=50.0), 80.0)                      # 30 s old on arrival
    assert stale_arm(out[-1])[2] == ["NO HEALTH REPORT for 30 s: raptor_serial_node silent"]


def test_health_markers_before_any_report_wait_the_timeout_then_say_so():
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    node.check(5.0)
    node.check(5.9)
    assert [len(m.markers) for m in out] == [1]
    node.check(6.2)
    assert stale_arm(out[-1])[2][0].startswith("NO HEALTH REPORT for 1.2 s")


def test_health_markers_keep_only_the_model_s_joints_of_a_flooded_report():
    """A report with 5000 made-up names (a wrong or fuzzed publisher): the texts'
    anchors still come from the arm's joints only, and nothing grows. Kept, the names
    made every later anchor cost time in proportion, until the node fell silent on
    /diagnostics (make test-long's topic fuzz)."""
    out = Recorder()
    node = health_markers.HealthMarkers(URDF, out)
    for batch in range(3):
        report = health_report(elbow_pivot=health.FLAG_FROZEN)
        report.name += ["made_up_%d_%d" % (batch, i) for i in range(5000)]
        report.position += [0.1] * 5000
        report.flags += [0] * 5000
        node.on_health(report, 1.0 + batch)
    assert set(node.positions) == set(REGISTRY.names) & set(URDF.joints)
    assert "frozen" in stale_arm(out[-1])[2][0]


def transform(stamp, x):
    message = TransformStamped()
    message.header.stamp = rospy.Time.from_sec(stamp)
    message.transform.translation.x = x
    return message


def test_the_tracer_grows_with_new_tf_only():
    out = Recorder()
    node = tracer.ToolTracer("base_link", "tool0", 10.0, out)
    assert node.on_transform(None, 1.0) is None
    node.on_transform(transform(1.0, 0.5), 1.0)
    node.on_transform(transform(1.0, 0.5), 1.05)                         # the same tf again
    node.on_transform(transform(1.1, 0.6), 1.1)
    assert len(out) == 2 and [p.x for p in out[-1].points] == [0.5, 0.6]
    assert out[-1].header.stamp.to_sec() == 1.1                          # never re-stamped


def test_the_tracer_makes_each_point_s_message_once_and_drops_it_with_the_point():
    out = Recorder()
    node = tracer.ToolTracer("base_link", "tool0", 1.0, out)             # a 1 s window
    for i in range(30):
        node.on_transform(transform(10.0 + 0.1 * i, 0.01 * i), 10.0 + 0.1 * i)
    last, before = out[-1], out[-2]
    # the lines are the trace's, in order, two points a segment
    assert [(a.x, b.x) for a, b in zip(last.points[::2], last.points[1::2])] == \
        [(a[0], b[0]) for a, b in node.trace.segments()]
    # a point still in the window is the same message as on the tick before
    assert last.points[0] is next(p for p in before.points if p.x == last.points[0].x)
    # only the window's points are kept
    assert set(node._points) == {p for pair in node.trace.segments() for p in pair}


def test_the_tracer_stops_while_health_is_silent_or_not_ok_and_leaves_a_gap():
    out = Recorder()
    node = tracer.ToolTracer("base_link", "tool0", 60.0, out)
    x = iter(0.1 * i for i in range(1, 100))
    node.on_health(health_report(stamp=10.0), 10.0)
    assert node.on_transform(transform(10.0, next(x)), 10.0)
    assert node.on_transform(transform(10.5, next(x)), 10.5)
    assert node.on_transform(transform(11.2, next(x)), 11.2) is None     # 1.2 s silent
    assert node.on_transform(transform(11.5, next(x)), 11.5) is None
    node.on_health(health_report(stamp=11.6), 11.6)                      # reports again
    assert node.on_transform(transform(11.7, next(x)), 11.7)
    node.on_health(health_report(link_state=health.LINK_STALE, stamp=11.8), 11.8)
    assert node.on_transform(transform(11.9, next(x)), 11.9) is None     # link not ok
    node.on_health(health_report(stamp=12.0), 12.0)
    assert node.on_transform(transform(12.1, next(x)), 12.1)
    assert node.on_transform(transform(12.2, next(x)), 12.2)
    # Drawn in pieces: 0.1-0.2, then (a gap) 0.5 alone, then (a gap) 0.7-0.8: no line is
    # drawn across a time the poses were not vouched for.
    pairs = [(round(a.x, 6), round(b.x, 6))
             for a, b in zip(out[-1].points[::2], out[-1].points[1::2])]
    assert pairs == [(0.1, 0.2), (0.7, 0.8)]
    assert out[-1].type == out[-1].LINE_LIST


def test_the_tracer_stops_while_a_joint_moving_the_tip_is_not_measured():
    """Its tf is held: the tip drawn is not where the arm is. The jaw does not move
    tool0, so a jaw that is not measured does not stop it."""
    out = Recorder()
    node = tracer.ToolTracer("base_link", "tool0", 10.0, out,
                             tip_joints=tracer.tip_joints(URDF, "tool0"))
    unmeasured = health.FLAG_NOT_MEASURED | health.FLAG_NOT_FINITE
    node.on_health(health_report(stamp=1.0, jaw=unmeasured), 1.0)
    assert node.on_transform(transform(1.0, 0.1), 1.0) is not None
    node.on_health(health_report(stamp=1.1, wrist_yaw=unmeasured), 1.1)
    assert node.on_transform(transform(1.1, 0.2), 1.1) is None
    node.on_health(health_report(stamp=1.2), 1.2)
    assert node.on_transform(transform(1.2, 0.3), 1.2) is not None
    assert not any(abs(a.x - 0.1) < 1e-9 and abs(b.x - 0.3) < 1e-9
                   for a, b in zip(out[-1].points[::2], out[-1].points[1::2]))


def test_the_tracer_of_a_live_source_waits_for_a_first_report():
    out = Recorder()
    sim = tracer.ToolTracer("base_link", "tool0", 10.0, out)             # sim, gui: none come
    assert sim.on_transform(transform(1.0, 0.5), 1.0)
    live = tracer.ToolTracer("base_link", "tool0", 10.0, out, require_health=True)
    assert live.on_transform(transform(1.0, 0.5), 1.0) is None
    live.on_health(health_report(stamp=1.05), 1.05)
    assert live.on_transform(transform(1.1, 0.6), 1.1)


class FakeCapture(object):
    def __init__(self, frames):
        self.frames = list(frames)
        self.rewound = 0

    def read(self):
        return (True, self.frames.pop(0)) if self.frames else (False, None)

    def set(self, prop, value):
        self.rewound += 1

    def release(self):
        pass


def test_the_camera_publishes_frames_loops_a_file_and_says_once_when_missing():
    out, logs = Recorder(), []
    capture = FakeCapture([np.zeros((4, 6, 3), np.uint8)])
    node = camera.CameraNode("video.avi", "camera", out, lambda: rospy.Time.from_sec(3.0),
                             lambda level, text: logs.append(level), lambda source: capture)
    assert node.step() and out[0].width == 6 and out[0].encoding == "bgr8"
    assert not node.step() and capture.rewound == 1                      # a file loops
    missing = camera.CameraNode("/dev/video9", "camera", out, None,
                                lambda level, text: logs.append(level), lambda source: None)
    assert not missing.step() and not missing.step()
    assert logs.count("error") == 1


def test_the_sim_publisher_stamps_each_pose_with_its_time():
    out = Recorder()
    node = sim_publisher.SimPublisher(lambda t: [t] * 6, out, rospy.Time.from_sec(10.0))
    node.publish(rospy.Time.from_sec(12.5))
    assert out[0].position[:6] == [2.5] * 6 and out[0].header.stamp.to_sec() == 12.5
    # every joint the URDF needs, the jaw too: without it rviz drew the jaws under the base
    assert out[0].name == list(REGISTRY.names)
    jaw = REGISTRY["jaw"]
    assert jaw.motion_range[0] <= out[0].position[6] <= jaw.motion_range[1]


def test_made_up_joint_names_are_not_kept_by_the_tf_publisher(publisher):
    """Only the tree's joints are held: a publisher of made-up names grows nothing."""
    node, tf, _ = publisher
    flood = joint_state(8.0, elbow_pivot=0.3)
    flood.name += ["made_up_%d" % i for i in range(5000)]
    flood.position += [0.1] * 5000
    node.on_joint_state(flood)
    assert set(node.held) == {"elbow_pivot"}
    assert tf[-1].transforms[0].child_frame_id == URDF.joints["elbow_pivot"].child


def test_a_second_source_is_left_out_of_tf_and_named_on_diagnostics():
    """Issue 20: a second publisher's poses interleaved with the arm's on tf (28 % of
    them in a probe) with one log line. Now tf follows the first source; the other is
    counted and the "Sources" status is ERROR naming both, until it stops."""
    import diagnostic_updater
    wall = [10.0]
    tf = Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(URDF), tf,
                                          Recorder(), lambda: rospy.Time.from_sec(1.0),
                                          topic="/raptor", wall=lambda: wall[0])

    def sources():
        return node.diagnose_sources(diagnostic_updater.DiagnosticStatusWrapper())

    def from_(caller, stamp, value):
        message = joint_state(stamp, elbow_pivot=value)
        message._connection_header = {"callerid": caller}
        node.on_joint_state(message)
    assert sources().message == "no joint state on /raptor yet"
    from_("/raptor_serial_node", 1.0, 0.3)
    assert (sources().level, sources().message) == (
        severity.OK, "one source on /raptor: /raptor_serial_node")
    for i in range(10):
        wall[0] += 0.01
        from_("/raptor_serial_node", 2.0 + i * 0.01, 0.3)
        from_("/rostopic_123", 2.005 + i * 0.01, 1.0)
    assert len(tf) == 11                 # the serial node's only
    status = sources()
    assert status.level == severity.ERROR
    assert status.message == ("two sources on /raptor: /raptor_serial_node and "
                              "/rostopic_123; tf follows /raptor_serial_node only")
    wall[0] += 1.5                        # the other stopped; the serial node goes on
    from_("/raptor_serial_node", 4.0, 0.3)
    assert sources().level == severity.OK
    wall[0] += 1.5                        # the serial node silent: a new one is followed
    from_("/raptor_serial_node_respawned", 6.0, 0.4)
    assert len(tf) == 13 and node.source.followed == "/raptor_serial_node_respawned"


def test_a_second_publisher_of_the_watched_topic_is_named_though_tf_reads_its_newest():
    """Issue 21: on a live source tf reads raptor/latest, which only the serial node
    publishes; a second publisher of /raptor reaches the node through on_source (raw,
    read only while the master lists two publishers) and is named as before, while tf
    still carries the serial node's poses only."""
    import diagnostic_updater
    wall = [10.0]
    tf = Recorder()
    node = state_publisher.StatePublisher(joint_transforms.JointTransforms(URDF), tf,
                                          Recorder(), lambda: rospy.Time.from_sec(1.0),
                                          topic="/raptor", wall=lambda: wall[0])

    def raw_from(caller):
        message = rospy.AnyMsg()
        message._connection_header = {"callerid": caller}
        node.on_source(message)
    node.on_joint_state(joint_state(1.0, elbow_pivot=0.3))       # raptor/latest
    for _ in range(5):
        wall[0] += 0.01
        raw_from("/raptor_serial_node")
        raw_from("/rostopic_123")
    node.on_joint_state(joint_state(1.1, elbow_pivot=0.31))
    status = node.diagnose_sources(diagnostic_updater.DiagnosticStatusWrapper())
    assert status.level == severity.ERROR
    assert status.message.startswith("two sources on /raptor: /raptor_serial_node and "
                                     "/rostopic_123")
    assert len(tf) == 2                    # both of the serial node's poses, none other

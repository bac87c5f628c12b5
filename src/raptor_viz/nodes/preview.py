"""raptor_preview: try a target before the move (docs/reach.md, "The preview").

Two ways to give a target:
  /clicked_point   geometry_msgs/PointStamped from rviz's Publish Point tool: a position
                   only target; transformed into base_link with tf2 when its frame is
                   another (one warning line when it cannot be);
  raptor_preview   an interactive_markers server (update topic raptor_preview/update,
                   feedback raptor_preview/feedback, as rviz's InteractiveMarkers display
                   uses them) with one 6-DOF marker at the jaws (tool0). It stands at the
                   measured tool0 until the operator drags it, then where it was left;
                   a drag is a full-pose target (the marker's axes are tool0's). When
                   that orientation cannot be reached, the position alone is solved and
                   the verdict says so.

Each target is solved from the newest measured pose (raptor, sensor_msgs/JointState,
~name_map as the other nodes) by raptor_viz.reach.preview, in a worker thread that takes
the newest target only (a drag sends dozens a second); a newer target (or a refusal)
gives up the search in progress at its next step (ik.Superseded): a target out of reach
takes seconds, and the click after it is answered at once instead. A target with a
solution is solved again, at most every RESOLVE_PERIOD_S, when the measured arm has
moved, so that the deltas stay those from the arm as it is. It publishes:
  raptor/preview/joint_states  sensor_msgs/JointState, URDF names: the best solution (and
                               the measured jaw), for raptor_preview_state_publisher
                               (prefix preview/). None before the first target; nothing
                               new without a solution (its tf stays at the last one, but
                               nothing draws it there). Repeated at REPEAT_HZ with a fresh
                               stamp, so that an rviz started later finds it;
  raptor/preview               raptor_viz/Preview: verdict, measured, preview, deltas,
                               flags, clearance (msg/Preview.msg);
  raptor/preview/markers       visualization_msgs/MarkerArray, what rviz draws of the
                               preview (display "Preview (PREVIEW)";
                               display/preview_markers.py: what is drawn, its colours
                               and sizes):
                               before the first target only the text NO_TARGET_TEXT above
                               the measured jaws: no arm, nothing over the measured arm,
                               whose colours and warnings must look as without a preview;
                               after a target the verdict text starting "PREVIEW" above it
                               and a target sphere (base_link), and with a solution the
                               preview arm: one MESH_RESOURCE per link with a visual, in
                               its preview/ frame (frame_locked), from
                               robot_description_preview (meshes, origins, scales, its
                               palette's colours) at ARM_ALPHA, a flagged link in its
                               severity's colour (amber, red) instead. Without a solution
                               no arm: an arm drawn always answers the target shown;
  raptor/workspace_envelope    visualization_msgs/Marker LINE_STRIP (base_link, latched):
                               the workspace section's outline in the arm's vertical
                               plane, turned with the measured azimuth; published again
                               when the azimuth has turned by ENVELOPE_TURN_RAD.
It never publishes on raptor, /tf or anything of the measured arm: its own arm goes to
tf through raptor_preview_state_publisher, every frame prefixed preview/.

A target the solver does not take (a coordinate or orientation not finite, or beyond any
reach: reach.ik.TargetRefused), from a click, a drag or tf, is refused: one warning line
(at most every WARNING_PERIOD), and the preview is withdrawn as for a joint not measured:
no preview arm, no more repeats of the last solution, and the text "PREVIEW refused: ..."
saying what is wrong above the measured jaws, in its level's colour. A solve that raises
anything else is logged with its traceback (rospy.logerr, throttled) and shown as
"PREVIEW failed: ...": either way the worker goes on with the next target.

Params: robot_description (the measured arm's URDF: joint names and the clearance
engine's geometry); robot_description_preview (the preview arm's URDF,
urdf/raptor_preview.urdf.xacro: its links' meshes and colours); ~vehicle (as
raptor_clearance's: a name in config/vehicle/, a path, or ""); ~name_map. Without coal
the clearance is not checked and every verdict says so. A bad param or data file stops
the node before it subscribes, with one line and exit status 2.

PreviewNode takes its publishers, marker server and tf lookup as arguments, so that it
can be driven without a master; main() makes the ROS connections.
"""
import math
import sys
import threading
import time
import traceback

import numpy as np
import rospy
from geometry_msgs.msg import Point, PointStamped, Pose, Quaternion, Vector3
from interactive_markers.interactive_marker_server import InteractiveMarkerServer
from sensor_msgs.msg import JointState
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import (InteractiveMarker, InteractiveMarkerControl,
                                    InteractiveMarkerFeedback, Marker, MarkerArray)

from raptor_viz.display import health_markers, joint_names, preview_markers as drawn
from raptor_viz.link import causes, severity
from raptor_viz.model import joints, kinematics, transforms, urdf_model
from raptor_viz.msg import Preview
from raptor_viz.nodes import newest_tf, refreshed_markers, reporting, running, tf_buffer
from raptor_viz.nodes.master_watch import watch_master
from raptor_viz.reach import ik, preview as preview_module

NAME = "raptor_preview"
BASE = "base_link"
PREFIX = "preview/"
MARKER_NAME = "preview_target"
WARNING_PERIOD = 10.0          # s between repeats of one log warning
#: How long (s) a /clicked_point waits for tf to its frame before it is refused.
TF_TIMEOUT_S = 0.2
#: The standing target is solved again at most this often (s) while the arm moves.
RESOLVE_PERIOD_S = 1.0
#: A joint that moved more than this (rad) since the last solve is "moved".
MOVED_RAD = 1e-3
#: The preview joint state is repeated this often (Hz) with a fresh stamp.
REPEAT_HZ = 2.0
#: The marker at the jaws, and before the first target the NO_TARGET_TEXT above them,
#: follow the measured tool0 at most this often (Hz): rviz redraws an interactive marker
#: for every pose update it gets.
FOLLOW_HZ = 5.0
#: The envelope is published again when the measured azimuth turned by this (rad, 1 deg).
ENVELOPE_TURN_RAD = math.radians(1.0)
#: rviz's interaction mode of each kind of drag control (display.preview_markers).
CONTROL_MODES = {drawn.ROTATE: InteractiveMarkerControl.ROTATE_AXIS,
                 drawn.MOVE: InteractiveMarkerControl.MOVE_AXIS}


def clear_all():
    """A DELETEALL in base_link: rviz applies a frameless one at once but queues framed
    markers to its next frame, so the array after it would clear nothing and old
    markers would stay drawn (docs/clearance.md)."""
    marker = Marker(action=Marker.DELETEALL)
    marker.header.frame_id = BASE
    return marker


def pose_matrix(pose):
    """4x4 of a geometry_msgs/Pose; ik.TargetRefused (a ValueError) when a value is not
    finite or its quaternion is no rotation (reach.preview.target_pose)."""
    return preview_module.target_pose(
        (pose.position.x, pose.position.y, pose.position.z),
        (pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w))


def to_pose(matrix):
    """The geometry_msgs/Pose of a 4x4."""
    translation, rotation = transforms.translation_quaternion(matrix)
    return Pose(position=Point(*translation), orientation=Quaternion(*rotation))


def text_marker(text, anchor, rgba):
    """The verdict text (base_link) at anchor (display.preview_markers.text_anchor)."""
    marker = Marker(type=Marker.TEXT_VIEW_FACING, ns=drawn.VERDICT_NS, id=0, text=text,
                    color=ColorRGBA(*rgba), scale=Vector3(0, 0, drawn.TEXT_HEIGHT_M),
                    pose=Pose(position=Point(*anchor), orientation=Quaternion(0, 0, 0, 1)))
    marker.header.frame_id = BASE
    return marker


def target_marker(position, rgba, stamp):
    """The target sphere (base_link) at position (3,)."""
    marker = Marker(type=Marker.SPHERE, ns=drawn.TARGET_NS, id=0, color=ColorRGBA(*rgba),
                    scale=Vector3(*(3 * [drawn.TARGET_DIAMETER_M])),
                    pose=Pose(position=Point(*map(float, position)),
                              orientation=Quaternion(0, 0, 0, 1)))
    marker.header.frame_id = BASE
    marker.header.stamp = stamp
    return marker


def arm_markers(visuals):
    """The preview arm (display.preview_markers.arm_drawing): each link's mesh in its
    preview/ frame (frame_locked: it moves with raptor_preview_state_publisher's tf).
    Stamp 0: rviz draws it on the newest tf."""
    items = []
    for index, visual in enumerate(visuals):
        marker = Marker(type=Marker.MESH_RESOURCE, ns=drawn.ARM_NS, id=index,
                        mesh_resource=visual.filename, frame_locked=True,
                        color=ColorRGBA(*visual.rgba), scale=Vector3(*visual.scale),
                        pose=Pose(position=Point(*visual.xyz), orientation=Quaternion(
                            *transforms.quaternion_from_rpy(visual.rpy))))
        marker.header.frame_id = PREFIX + visual.link
        items.append(marker)
    return items


def envelope_marker(points, stamp):
    """The workspace envelope: a LINE_STRIP through points ((x, y, z) in base_link)."""
    marker = Marker(type=Marker.LINE_STRIP, ns=drawn.ENVELOPE_NS, id=0,
                    color=ColorRGBA(*drawn.ENVELOPE_RGBA),
                    scale=Vector3(drawn.ENVELOPE_WIDTH_M, 0, 0),
                    points=[Point(*map(float, p)) for p in points])
    marker.pose.orientation.w = 1.0
    marker.header.frame_id = BASE
    marker.header.stamp = stamp
    return marker


def six_dof_marker(pose):
    """The 6-DOF interactive marker at the jaws: a sphere to see it by, and a move and a
    rotate control about each axis (display.preview_markers.handles)."""
    marker = InteractiveMarker()
    marker.header.frame_id = BASE
    marker.name = MARKER_NAME
    marker.description = "PREVIEW target (drag)"
    marker.scale = drawn.MARKER_SCALE_M
    marker.pose = pose
    sphere = Marker(type=Marker.SPHERE, scale=Vector3(*(3 * [drawn.TARGET_DIAMETER_M])),
                    color=ColorRGBA(*drawn.PREVIEW_RGBA))
    sphere.pose.orientation.w = 1.0
    body = InteractiveMarkerControl(always_visible=True, markers=[sphere])
    body.orientation.w = 1.0
    marker.controls.append(body)
    for handle in drawn.handles():
        control = InteractiveMarkerControl(name=handle.name,
                                           interaction_mode=CONTROL_MODES[handle.kind])
        control.orientation = Quaternion(*handle.orientation)
        control.markers = handle_shapes(handle)
        marker.controls.append(control)
    return marker


def handle_shapes(handle):
    """A control's own shapes, which rviz draws instead of its red-green-blue default:
    a ring of triangles to rotate, two arrows to move."""
    orientation, colour = Quaternion(*handle.orientation), ColorRGBA(*handle.rgba)
    if handle.kind == drawn.ROTATE:
        shapes = [Marker(type=Marker.TRIANGLE_LIST, scale=Vector3(1, 1, 1), color=colour,
                         points=[Point(*p) for p in drawn.ring_triangles()])]
    else:
        shapes = [Marker(type=Marker.ARROW, color=colour, scale=Vector3(*drawn.ARROW_SCALE),
                         points=[Point(*start), Point(*end)])
                  for start, end in drawn.arrow_segments()]
    for shape in shapes:
        shape.pose.orientation = orientation
    return shapes


class PreviewNode(object):
    """previewer: reach.preview.Previewer; outline: (N, 2) of the workspace section (r, z);
    names: display.joint_names.JointNames of the URDF's joints; publishers: callables or
    rospy Publishers (.publish) for joint states, Preview, MarkerArray, envelope Marker;
    server: an InteractiveMarkerServer or None; lookup: (target frame, source frame) ->
    4x4 or raises (tf2); visuals: [ArmVisual] of the preview arm
    (display.preview_markers.arm_visuals); jaw: the jaw joint's name or None."""

    def __init__(self, previewer, outline, names, joint_publisher, preview_publisher,
                 marker_publisher, envelope_publisher, server, lookup, visuals, jaw=None,
                 wall=time.monotonic):
        self.previewer = previewer
        self.outline = outline
        self.names = names
        self.joint_publisher = joint_publisher
        self.preview_publisher = preview_publisher
        self.marker_publisher = marker_publisher
        self.envelope_publisher = envelope_publisher
        self.server = server
        self.lookup = lookup
        self.visuals = list(visuals)
        self.jaw = jaw
        self.wall = wall
        self.arm = list(kinematics.ARM_JOINTS)
        self.lock = threading.Condition()
        self.measured = None          # (six values, jaw or None)
        self.pending = None           # the newest target not yet solved: (kind, value)
        self.standing = None          # the last target solved, and the pose it was from
        self.last_joint_state = None  # the preview joint state last published
        self.dragged = False
        self.followed_at = None
        self.idle_at = None           # when NO_TARGET_TEXT last followed the measured tool0
        self.targeted = False         # a target was asked for: no more NO_TARGET_TEXT
        # what the 3D view says now, (level, text), for /diagnostics (diagnose)
        self.said = (severity.OK, drawn.NO_TARGET_TEXT)
        self.worker_alive = lambda: True   # main() gives the worker thread's is_alive
        self.envelope_azimuth = None
        self.solved_at = None
        self.unmeasured = []          # arm joints the newest joint state did not measure
        self.unmeasured_at = None     # when the text saying so was last published
        # A target was refused (or its solve failed) after the last one asked for: the
        # answer to an older one, still being solved, is not shown over the refusal.
        self.withdrawn = False

    # -- input ------------------------------------------------------------------------
    def on_joint_state(self, message):
        names, warnings = self.names.check(message.name, (getattr(
            message, "_connection_header", None) or {}).get("callerid", "?"))
        for warning in warnings:
            rospy.logwarn(warning)
        if len(names) != len(message.position):
            return
        positions = dict(zip(names, message.position))
        q = [positions.get(n, math.nan) for n in self.arm]
        missing = [n for n, v in zip(self.arm, q) if not math.isfinite(v)]
        if missing:     # a joint not measured: no solution from a pose it is not part of
            self.incomplete(missing)
            return
        absurd = [n for n, v in zip(self.arm, q) if abs(v) > ik.MAX_READING_RAD]
        if absurd:      # no real reading: nothing can be solved from it (ik.check_current)
            self.incomplete(absurd, "PREVIEW no answer: %s beyond any reading (more than "
                            "%g rad)" % (", ".join(absurd), ik.MAX_READING_RAD))
            return
        jaw = positions.get(self.jaw) if self.jaw else None
        with self.lock:
            self.measured = (np.array(q, dtype=float), jaw)
            if self.unmeasured:           # measured again: solve the standing target anew
                self.unmeasured = []
                if self.standing is not None and self.pending is None:
                    self.pending = self.standing[0]
            self.lock.notify()
        self.follow(np.array(q, dtype=float))
        self.show_envelope(q[0])
        self.no_target_yet(q)

    def incomplete(self, missing, text=None):
        """Some arm joint is not measured (raptor_serial_node leaves it out of raptor),
        or reads what no joint can (text says so): the preview arm is withdrawn, targets
        wait, and the 3D view says why (at FOLLOW_HZ), above the last measured jaws."""
        with self.lock:
            now = self.wall()
            if missing == self.unmeasured and self.unmeasured_at is not None \
                    and now - self.unmeasured_at < 1.0 / FOLLOW_HZ:
                return
            first = missing != self.unmeasured
            self.unmeasured, self.unmeasured_at = list(missing), now
            self.last_joint_state = None     # no more repeats of a solution from then
            measured = self.measured
            text = text or causes.no_answer("PREVIEW", unmeasured=missing)
            self.said = (severity.ERROR, text)
            marker = text_marker(text, self.over_jaws(measured),
                                 severity.text_rgba(severity.ERROR))
            self.marker_publisher.publish(MarkerArray(markers=[clear_all(), marker]))
        if first:
            rospy.logwarn("raptor_preview: %s: no target is solved until it is measured"
                          % text)

    def over_jaws(self, measured):
        """A text's anchor without a target: over the measured tool0, above the arm
        (measured: (six values, jaw) or None)."""
        return drawn.anchor_over_jaws(None if measured is None else measured[0],
                                      self.previewer.solver.table)

    def no_target_yet(self, q):
        """Until the first target, only NO_TARGET_TEXT above the measured jaws (at
        FOLLOW_HZ): no preview arm and no preview joint state, so that rviz draws nothing
        over the measured arm and its warnings keep their colours (a translucent arm over
        it would turn its orange olive, a red warning grey)."""
        with self.lock:      # held while publishing: a target's markers are never undone
            if self.targeted:
                return
            now = self.wall()
            if self.idle_at is not None and now - self.idle_at < 1.0 / FOLLOW_HZ:
                return
            self.idle_at = now
            self.said = (severity.OK, drawn.NO_TARGET_TEXT)
            self.marker_publisher.publish(MarkerArray(markers=[clear_all(), text_marker(
                drawn.NO_TARGET_TEXT, drawn.anchor_over_jaws(q, self.previewer.solver.table),
                drawn.PREVIEW_RGBA)]))

    def on_clicked_point(self, message):
        frame = message.header.frame_id.lstrip("/") or BASE
        point = np.array([message.point.x, message.point.y, message.point.z, 1.0])
        try:     # named as clicked, before tf mixes a nan into every coordinate
            ik.refuse_non_finite("target", "xyz", point[:3])
        except ik.TargetRefused as error:
            self.refuse(error)
            return
        point = self.in_base(frame, point, "clicked point")
        if point is None:
            return
        try:
            position = self.previewer.solver.check_position(point[:3])
        except ik.TargetRefused as error:
            self.refuse(error)
            return
        self.request(("position", position))

    def in_base(self, frame, value, what):
        """value (a point (4,) or a pose 4x4 in frame) in base_link, or None when tf
        cannot transform it: dropped with one line per WARNING_PERIOD (a drag sends
        dozens a second)."""
        if frame == BASE:
            return value
        try:
            return self.lookup(BASE, frame).dot(value)
        except Exception as error:   # tf2's exceptions have no common base but this
            rospy.logwarn_throttle(WARNING_PERIOD, "%s in %s cannot be transformed into "
                                   "%s: %s: ignored" % (what, frame, BASE, error))
            return None

    def on_feedback(self, feedback):
        if feedback.event_type not in (InteractiveMarkerFeedback.POSE_UPDATE,
                                       InteractiveMarkerFeedback.MOUSE_UP):
            return
        frame = feedback.header.frame_id.lstrip("/") or BASE
        self.dragged = True        # moved by the operator: it no longer follows the arm
        try:
            pose = pose_matrix(feedback.pose)
        except ik.TargetRefused as error:
            self.refuse(error)
            return
        pose = self.in_base(frame, pose, "marker pose")
        if pose is None:
            return
        try:
            pose = self.previewer.solver.check_pose(pose)
        except ik.TargetRefused as error:
            self.refuse(error)
            return
        self.request(("pose", pose))

    def request(self, target):
        with self.lock:
            self.targeted = True
            self.withdrawn = False
            self.pending = target
            self.lock.notify()

    def refuse(self, error):
        """A target the solver does not take (ik.TargetRefused): one warning line at most
        every WARNING_PERIOD (a drag sends dozens a second), and the preview withdrawn,
        saying why (withdraw)."""
        rospy.logwarn_throttle(WARNING_PERIOD, "%s: target refused: %s" % (NAME, error))
        self.withdraw(preview_module.refused_text(error))

    def failed(self, error):
        """A solve raised (a bug, not a target): its traceback in the log at most every
        WARNING_PERIOD, and the preview withdrawn, saying so (withdraw)."""
        rospy.logerr_throttle(WARNING_PERIOD, "%s: solving a target failed; the worker "
                              "goes on with the next one:\n%s" % (NAME, traceback.format_exc()))
        self.withdraw(preview_module.failed_text(error))

    def withdraw(self, text):
        """The preview has no answer for the newest target: as for a joint not measured
        (incomplete), the preview arm and the target sphere go, the last solution is not
        repeated, and "PREVIEW <text>" stands above the measured jaws in its level's
        colour; nothing older is solved again or shown over it (until the next target)."""
        with self.lock:      # held while publishing: a solve ending now does not undo it
            self.targeted = True
            self.withdrawn = True
            self.pending = self.standing = self.last_joint_state = None
            self.said = (preview_module.REFUSED_LEVEL, "PREVIEW %s" % text)
            marker = text_marker("PREVIEW %s" % text, self.over_jaws(self.measured),
                                 drawn.level_rgba(preview_module.REFUSED_LEVEL))
            self.marker_publisher.publish(MarkerArray(markers=[clear_all(), marker]))
            # The console (and any reader of raptor/preview) must not go on showing the
            # verdict and the deltas of the target before: no answer, no arrays.
            answer = Preview(verdict=preview_module.NO_ANSWER, text=text,
                             out_of_reach_m=0.0, has_solution=False)
            answer.header.stamp = rospy.Time.now()
            answer.header.frame_id = BASE
            answer.target.orientation.w = 1.0
            answer.clearance_distance = float("inf")
            self.preview_publisher.publish(answer)

    # -- the marker and the envelope --------------------------------------------------
    def follow(self, q):
        """Before the first drag, the marker stands at the measured tool0."""
        if self.server is None or self.dragged:
            return
        now = self.wall()
        if self.followed_at is not None and now - self.followed_at < 1.0 / FOLLOW_HZ:
            return
        self.followed_at = now
        self.server.setPose(MARKER_NAME,
                            to_pose(kinematics.forward(q, self.previewer.solver.table)))
        self.server.applyChanges()

    def show_envelope(self, azimuth):
        if self.envelope_azimuth is not None and \
                abs(azimuth - self.envelope_azimuth) < ENVELOPE_TURN_RAD:
            return
        self.envelope_azimuth = azimuth
        self.envelope_publisher.publish(envelope_marker(
            preview_module.turned(self.outline, azimuth), rospy.Time.now()))

    # -- solving ----------------------------------------------------------------------
    def next_target(self, stop):
        """The newest pending target with the newest measured pose, or the standing one
        again when the arm moved; None when stopped."""
        with self.lock:
            while not stop.is_set():
                if self.unmeasured:       # no solution from a pose that is not measured
                    self.lock.wait(0.1)
                    continue
                if self.measured is not None and self.pending is not None:
                    target, self.pending = self.pending, None
                    return target, self.measured
                if self.measured is not None and self.standing is not None:
                    target, q_then, had = self.standing
                    due = self.solved_at is None or \
                        self.wall() - self.solved_at >= RESOLVE_PERIOD_S
                    if had and due and np.max(np.abs(self.measured[0] - q_then)) > MOVED_RAD:
                        return target, self.measured
                self.lock.wait(0.1)
        return None

    def run(self, stop):
        while not stop.is_set():
            item = self.next_target(stop)
            if item is None:
                return
            (kind, value), (q, jaw) = item
            try:
                self.solve(kind, value, q, jaw)
            except ik.Superseded:     # a newer target (or a refusal) came: it is next
                continue
            except ik.TargetRefused as error:    # the callbacks check: this is a safety net
                self.refuse(error)
            except Exception as error:   # one target's bug must not end the worker
                if isinstance(error, rospy.ROSException) and \
                        rospy.core.is_shutdown_requested():   # topics close under a solve
                    return
                self.failed(error)

    def superseded(self):
        """Whether the target being solved is no longer wanted: a newer one waits, or
        the preview was withdrawn. Asked at each step of a search (an out-of-reach
        target takes seconds): a click is answered at once, not after it. Read without
        the lock: a value a step late only delays the answer by that step."""
        return self.pending is not None or self.withdrawn

    def solve(self, kind, value, q, jaw):
        if kind == "position":
            result = self.previewer.preview(q, position=value, jaw=jaw,
                                            cancelled=self.superseded)
            target = transforms.homogeneous(value, (0.0, 0.0, 0.0, 1.0))
        else:
            result = self.previewer.preview(q, pose=value, jaw=jaw, cancelled=self.superseded)
            target = value
        with self.lock:      # held while publishing: a refusal meanwhile is not undone
            if self.withdrawn:      # refused after this target was taken: not shown
                return result
            self.solved_at = self.wall()
            self.standing = ((kind, value), q, result.has_solution)
            self.publish(result, kind, target, q, jaw)
        return result

    def publish(self, result, kind, target, q, jaw):
        stamp = rospy.Time.now()
        if result.has_solution:
            state = JointState(name=self.arm, position=[float(v) for v in q + result.delta])
            if self.jaw and jaw is not None and math.isfinite(jaw):
                state.name = self.arm + [self.jaw]
                state.position = state.position + [float(jaw)]
            state.header.stamp = stamp
            self.last_joint_state = state
            self.joint_publisher.publish(state)
        self.preview_publisher.publish(self.message(result, target, kind == "pose", stamp))
        self.marker_publisher.publish(self.markers(result, target, stamp))

    def repeat(self):
        """The last preview joint state again with a fresh stamp (tf is not latched)."""
        state = self.last_joint_state
        if state is None:
            return
        again = JointState(name=state.name, position=state.position)
        again.header.stamp = rospy.Time.now()
        self.joint_publisher.publish(again)

    def message(self, result, target, full_pose, stamp):
        out = Preview()
        out.header.stamp = stamp
        out.header.frame_id = BASE
        out.verdict = result.verdict
        out.text = result.text
        out.out_of_reach_m = result.out_of_reach_m
        out.target = to_pose(target)
        out.full_pose = full_pose
        out.position_only = result.position_only
        out.has_solution = result.has_solution
        out.branch = result.branch
        out.name = self.arm
        out.measured = [float(v) for v in result.measured]
        # preview = measured + delta: a continuous wrist is shown the short way from it
        out.preview = [float(v) for v in result.measured + result.delta]
        out.delta = [float(v) for v in result.delta]
        out.level = list(result.joint_levels)
        out.flag = list(result.joint_flags)
        out.clearance_checked = result.clearance_checked
        out.clearance_level = result.clearance_level
        out.clearance_distance = result.clearance_distance
        if result.collision_pair:
            out.collision_pair_a, out.collision_pair_b = result.collision_pair
        return out

    @staticmethod
    def verdict_level(result):
        level = max([result.clearance_level] + list(result.joint_levels))
        return severity.ERROR if result.verdict != preview_module.REACHABLE else level

    def verdict_color(self, result):
        return drawn.level_rgba(self.verdict_level(result))

    def diagnose(self, stat):
        """The "Preview" status: what the 3D view says now, at its level; ERROR if the
        solver's worker thread has stopped (no target would ever be solved again)."""
        with self.lock:
            level, text = self.said
            unmeasured = list(self.unmeasured)
        if not self.worker_alive() and not rospy.core.is_shutdown_requested():
            level, text = severity.ERROR, ("the solver thread stopped: no target is "
                                           "solved; restart raptor_preview")
        stat.summary(level, text)
        stat.add("Arm joints not measured", ", ".join(unmeasured) or "none")
        stat.add("Last solve (s ago)", "%.1f" % (self.wall() - self.solved_at)
                 if self.solved_at is not None else "none yet")
        return stat

    def markers(self, result, target, stamp):
        """The verdict text over the target and above both arms, the target sphere, and
        with a solution the preview arm (display.preview_markers.arm_drawing)."""
        rgba = self.verdict_color(result)
        position = target[:3, 3]
        arms = [result.measured] + ([result.solution] if result.solution is not None else [])
        self.said = (self.verdict_level(result), "PREVIEW %s" % result.text)
        text = text_marker("PREVIEW %s" % result.text, drawn.text_anchor(
            position, [q for q in arms if q is not None and len(q) == 6],
            self.previewer.solver.table), rgba)
        text.header.stamp = stamp
        items = [clear_all(), text, target_marker(position, rgba, stamp)]
        if result.has_solution:
            items.extend(arm_markers(drawn.arm_drawing(self.visuals, result.link_levels)))
        return MarkerArray(markers=items)


def tf_lookup(listener):
    """listener: a nodes.newest_tf.NewestTfListener."""
    def lookup(target, source):
        t = listener.lookup(target, source, TF_TIMEOUT_S).transform
        return transforms.homogeneous((t.translation.x, t.translation.y, t.translation.z),
                                      (t.rotation.x, t.rotation.y, t.rotation.z,
                                       t.rotation.w))
    return lookup


def main():
    rospy.init_node(NAME)
    watch_master(keep=("robot_description",))
    try:
        urdf = urdf_model.UrdfModel(rospy.get_param("robot_description"))
        engine, reason = preview_module.clearance_engine(urdf, rospy.get_param("~vehicle", ""))
        # the joints a joint state gives: not the fixed ones, not a mimic
        known = [n for n, j in urdf.joints.items() if j.type != "fixed" and j.mimic is None]
        names = joint_names.JointNames(
            known, joint_names.parse_name_map(rospy.get_param("~name_map", None), known))
        registry = joints.load()
        preview_xml = rospy.get_param("robot_description_preview", None)
        if preview_xml is None:
            raise ValueError("robot_description_preview: not set (launch/preview.launch "
                             "loads it): no preview arm to draw")
        visuals = drawn.arm_visuals(preview_xml)
    except (ValueError, KeyError) as error:   # DataFileError is a ValueError
        sys.stderr.write("%s: %s\n" % (NAME, error))
        return reporting.stay_down(str(error))
    solver = ik.Solver(clearance=engine)
    previewer = preview_module.Previewer(solver, health_markers.joint_child_links(urdf),
                                         reason or "")
    outline = preview_module.envelope_outline(solver.section())
    jaws = [n for n in registry.names if n not in kinematics.ARM_JOINTS and n in urdf.joints]
    # not tf2_ros.Buffer: tf can end a node; not TransformListener: it decodes all of /tf
    listener = newest_tf.NewestTfListener(tf_buffer.CheckedBuffer(urdf=urdf))
    server = InteractiveMarkerServer(NAME)
    node = PreviewNode(
        previewer, outline, names,
        rospy.Publisher("raptor/preview/joint_states", JointState, queue_size=5),
        rospy.Publisher("raptor/preview", Preview, queue_size=5, latch=True),
        refreshed_markers.RefreshedMarkers(rospy.Publisher(
            "raptor/preview/markers", MarkerArray, queue_size=2, latch=True)).start(),
        rospy.Publisher("raptor/workspace_envelope", Marker, queue_size=1, latch=True),
        server, tf_lookup(listener), visuals, jaws[0] if jaws else None)
    server.insert(six_dof_marker(Pose(orientation=Quaternion(0, 0, 0, 1))),
                  node.on_feedback)
    server.applyChanges()
    rospy.Subscriber("raptor", JointState, node.on_joint_state, queue_size=10)
    rospy.Subscriber("/clicked_point", PointStamped, node.on_clicked_point, queue_size=5)
    rospy.loginfo("%s: click a point (Publish Point) or drag the marker %s; clearance: %s",
                  NAME, MARKER_NAME, "checked" if engine is not None else reason)

    def repeat(_):
        with running.quiet_at_shutdown():
            node.repeat()
    timer = rospy.Timer(rospy.Duration(1.0 / REPEAT_HZ), repeat)
    worker = running.WorkerThread(node.run, "preview")
    node.worker_alive = worker.is_alive
    worker.start()
    reporting.start("raptor", [("Preview", node.diagnose)])
    try:
        worker.spin()
    finally:
        timer.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())

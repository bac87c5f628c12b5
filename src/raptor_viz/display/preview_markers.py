"""What the 3D view shows of the preview (raptor/preview/markers and the marker at the
jaws, docs/reach.md "The preview"), as plain data: the preview arm's links and their
colours, the verdict text, its colour and where it stands, the target sphere's size,
the workspace envelope's line, and the drag handles. No ROS: raptor_preview
(nodes/preview.py) makes the messages from these.

The preview arm is drawn from robot_description_preview (urdf/raptor_preview.urdf.xacro):
one mesh per link with a visual, in its material's colour, translucent; a flagged link
in its severity's colour instead (raptor_viz.link.severity, as the health warnings and
the clearance: one meaning of red and amber everywhere).
"""
import collections
import math

import numpy as np

from raptor_viz.display import health_markers
from raptor_viz.link import severity
from raptor_viz.model import kinematics, urdf_model

#: The preview's own colour (cyan): the verdict text and target when nothing is flagged;
#: the preview arm's materials are urdf/raptor_preview.urdf.xacro's.
PREVIEW_RGBA = (0.15, 0.80, 1.00, 0.95)
#: The 3D view's text before the first target (no preview arm is drawn then).
NO_TARGET_TEXT = "PREVIEW: no target yet"
ENVELOPE_RGBA = (0.30, 0.60, 1.00, 0.7)
ENVELOPE_WIDTH_M = 0.006
TARGET_DIAMETER_M = 0.04
#: The verdict text above the arm, as the health and clearance texts are (their height,
#: and a line below the clearance's: display/health_markers.py, clearance_markers.py),
#: so that neither arm hides it: this far (m) above the highest joint origin of the
#: measured and the preview arm, or above the target if that is higher.
TEXT_HEIGHT_M = health_markers.TEXT_HEIGHT_M
TEXT_LIFT_M = health_markers.LABEL_LIFT_M - 2 * health_markers.LINE_SPACING_M
#: The preview arm's opacity: translucent, so that the measured arm shows through where
#: the two overlap (the RobotModel display it replaces had Alpha 0.45).
ARM_ALPHA = 0.45
#: The marker namespaces: the verdict text, the target sphere, the preview arm's links,
#: the envelope.
VERDICT_NS = "preview_verdict"
TARGET_NS = "preview_target"
ARM_NS = "preview_arm"
ENVELOPE_NS = "workspace_envelope"
#: The size (m) of the 6-DOF marker at the jaws.
MARKER_SCALE_M = 0.25
#: The drag handles' colours, one per axis of tool0. rviz's own handles are red, green
#: and blue for x, y and z; red is a warning's colour on this display (ISA-101: colour
#: only for what is abnormal), so the handles are drawn here, x in violet instead.
HANDLE_RGBA = {"x": (0.55, 0.35, 0.95, 0.8), "y": (0.20, 0.70, 0.35, 0.8),
               "z": (0.15, 0.45, 0.95, 0.8)}
#: The handles' sizes, as fractions of MARKER_SCALE_M (rviz's defaults are about these):
#: the rotate ring's inner and outer radius, the move arrows' start and end.
RING_RADII = (0.40, 0.48)
ARROW_SPAN = (0.52, 0.80)
RING_SEGMENTS = 36
#: A move arrow's shaft diameter, head diameter and head length (m).
ARROW_SCALE = (0.1 * MARKER_SCALE_M, 0.2 * MARKER_SCALE_M, 0.12 * MARKER_SCALE_M)
#: rviz's convention: a control acts along its own x axis; these quaternions (x, y, z, w)
#: turn x onto x, z and y (the interactive_markers tutorials' orientations).
_HALF = math.sqrt(0.5)
HANDLE_AXES = (("x", (_HALF, 0, 0, _HALF)), ("z", (0, _HALF, 0, _HALF)),
               ("y", (0, 0, _HALF, _HALF)))
#: A control's kinds: turned about its axis (a ring) or moved along it (two arrows).
ROTATE, MOVE = "rotate", "move"

ArmVisual = collections.namedtuple("ArmVisual", "link filename xyz rpy scale rgba")
ArmVisual.__doc__ = """A link's mesh: file, origin in the link frame (xyz, rpy), scale,
and its colour (r, g, b, a)."""
Handle = collections.namedtuple("Handle", "name kind orientation rgba")
Handle.__doc__ = """A drag control of the marker at the jaws: name ("rotate_x"), kind
(ROTATE or MOVE), orientation (x, y, z, w) of its axis, the colour of its shape."""


def arm_visuals(xml_text, param="robot_description_preview"):
    """The preview arm's links as drawn: [ArmVisual] of each link with a mesh visual, its
    colour the visual's material (inline or the URDF's named one). ValueError naming
    `param` and the link when the URDF is no URDF or a visual has no colour: the preview
    arm is never drawn in a colour nobody chose."""
    urdf = urdf_model.read(xml_text, param)
    visuals = []
    for link in urdf.links:
        visual = urdf.visual(link)
        if visual is None:
            continue
        rgba = urdf.visual_rgba(link)
        if rgba is None:
            raise ValueError("%s: link %s: its visual has no material colour (rgba)"
                             % (param, link))
        visuals.append(ArmVisual(link, visual.filename, visual.xyz, visual.rpy,
                                 visual.scale, rgba))
    if not visuals:
        raise ValueError("%s: no link with a mesh visual: nothing to draw" % param)
    return visuals


def arm_drawing(visuals, link_levels):
    """The preview arm as drawn: each of visuals ([ArmVisual]) in its palette colour at
    ARM_ALPHA, or in its severity's at ARM_ALPHA when link_levels (link -> level) flags
    its link."""
    drawn = []
    for visual in visuals:
        level = link_levels.get(visual.link, severity.OK)
        rgba = visual.rgba[:3] + (ARM_ALPHA,) if level <= severity.OK else \
            severity.rgba(level, ARM_ALPHA)
        drawn.append(visual._replace(rgba=rgba))
    return drawn


def level_rgba(level):
    """The verdict's colour: the preview's own at OK, else its severity's."""
    return severity.rgba(level, 0.95) if level > severity.OK else PREVIEW_RGBA


def text_anchor(position, arms, table):
    """Where a verdict text about `position` (3,) stands: over it, TEXT_LIFT_M above it
    or above the highest joint origin of the arms (six joint values each), if higher.
    table: the D-H table (model.kinematics)."""
    heights = [float(position[2])]
    for q in arms:
        heights += [float(z) for z in
                    kinematics.forward_frames(np.asarray(q, dtype=float), table)[:, 2, 3]]
    return (float(position[0]), float(position[1]), max(heights) + TEXT_LIFT_M)


def anchor_over_jaws(q, table):
    """Where a text without a target stands: over the tool0 of the measured q (six joint
    values), above the arm; over base_link's origin before the first measured pose (q
    None)."""
    if q is None:
        return text_anchor(np.zeros(3), [], table)
    tool0 = kinematics.forward(np.asarray(q, dtype=float), table)[:3, 3]
    return text_anchor(tool0, [q], table)


def handles():
    """The six drag controls, in order: a rotate and a move control about each of tool0's
    x, z and y axes (the marker's pose turns with tool0)."""
    return [Handle("%s_%s" % (kind, axis), kind, orientation, HANDLE_RGBA[axis])
            for axis, orientation in HANDLE_AXES for kind in (ROTATE, MOVE)]


def ring_triangles():
    """A rotate control's shape: a flat ring about the control's x axis, as triangles
    (three (x, y, z) points each, in the control's frame). rviz draws a control's own
    shapes instead of its default, red-green-blue ones."""
    inner, outer = (MARKER_SCALE_M * r for r in RING_RADII)
    points = []
    for i in range(RING_SEGMENTS):
        a, b = (2 * math.pi * k / RING_SEGMENTS for k in (i, i + 1))
        corners = [(0, r * math.cos(t), r * math.sin(t))
                   for r, t in ((inner, a), (outer, a), (outer, b), (inner, b))]
        points += [corners[0], corners[1], corners[2], corners[0], corners[2], corners[3]]
    return points


def arrow_segments():
    """A move control's shape: two arrows ((start, end) points), out along the control's
    x axis both ways."""
    start, end = (MARKER_SCALE_M * f for f in ARROW_SPAN)
    return [((sign * start, 0, 0), (sign * end, 0, 0)) for sign in (1, -1)]

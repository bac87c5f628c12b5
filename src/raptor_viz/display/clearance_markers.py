"""What the 3D view shows of a pose's clearance (raptor_viz/Clearance), as plain data:
a line between the two closest points with the distance as text above the arm, the two bodies of the
pair coloured by its severity, and the seabed as a translucent plane. No ROS.

The colours are the severity table's (raptor_viz.link.severity), as the health warnings'
(display/health_markers.py): an operator sees one meaning of red and amber everywhere.
An OK pair draws nothing: no permanent label sits in the arm at rest (issue 19; the
console's banner and plot show the closest pair at any time). The line and the distance
appear when the pair comes within its warning distance. The pose itself is
never drawn anywhere but where it was measured: this only adds to the view.

Bodies are named as the engine names them (raptor_viz.clearance.engine): a link of the
arm, a vehicle part or the seabed. This layer does not import the engine; the caller
says which names are fixed bodies (their shapes) and which is the seabed.
"""
import collections
import math

from raptor_viz.display import health_markers
from raptor_viz.link import severity

#: The seabed plane when it is not part of a warning: sand, translucent, so that the arm
#: below it (a contact) still shows through.
SEABED_RGBA = (0.76, 0.70, 0.50, 0.35)
#: Its side (m), centred under base_link: wider than the arm's 1.64 m reach both ways.
SEABED_SIDE_M = 4.0
SEABED_THICKNESS_M = 0.002
#: A coloured body's alpha: translucent, so that the measured arm stays visible inside it.
BODY_ALPHA = 0.6
#: The distance text sits above the arm, as the health warnings' texts do
#: (display/health_markers.py), and one of their lines lower, so that the two never
#: overlap: this far (m) above the arm's highest link origin (or the line's middle, if
#: that is higher). At a contact the line's middle is inside the arm: a text there hid.
TEXT_LIFT_M = health_markers.LABEL_LIFT_M - health_markers.LINE_SPACING_M
#: The text's height (m), as the health warnings'.
TEXT_HEIGHT_M = health_markers.TEXT_HEIGHT_M

Line = collections.namedtuple("Line", "start end color")
Line.__doc__ = "From point start to end (3,) in base_link."
Label = collections.namedtuple("Label", "position text color")
LinkBody = collections.namedtuple("LinkBody", "link color")
LinkBody.__doc__ = "A link of the arm, drawn again as its visual mesh, in its own frame."
FixedBody = collections.namedtuple("FixedBody", "name type dimensions pose color")
FixedBody.__doc__ = """A vehicle part: type box (dimensions: x, y, z side lengths) or
cylinder (radius, length along its z); pose 4x4 in base_link."""
SeabedPlane = collections.namedtuple("SeabedPlane", "depth side thickness color")
SeabedPlane.__doc__ = "A square of side `side` at z = -depth in base_link."


def format_distance(distance):
    """'43 mm', 'contact' (0), '12 mm overlap', 'no pair checked' (inf)."""
    if math.isinf(distance):
        return "no pair checked"
    millimetres = distance * 1000.0
    if abs(millimetres) < 0.5:
        return "contact"
    if millimetres < 0:
        return "%.0f mm overlap" % -millimetres
    return "%.0f mm" % millimetres


def describe(result):
    """One line for the operator: 'gripper - vehicle/porch: 43 mm'."""
    if result.pair is None:
        return format_distance(result.distance)
    return "%s - %s: %s" % (result.pair[0], result.pair[1], format_distance(result.distance))


def color_of(level, alpha=BODY_ALPHA):
    return severity.rgba(level, alpha) if level != severity.OK else None


def drawing(result, fixed_bodies, seabed_name, seabed_depth, arm_top=None):
    """The items to draw for one clearance.

    result: fields distance, pair (a, b) or None, point_a, point_b (3,), level (the
    engine's Clearance or an equivalent); fixed_bodies: {body name: shape with type,
    dimensions, pose} (the vehicle's parts, as the engine names them); seabed_name: the
    engine's name of the seabed body; seabed_depth: m below base_link, or None (none
    checked: no plane drawn); arm_top: z (m, base_link) of the arm's highest link origin,
    or None (the text then goes above the line's middle only)."""
    items = []
    level_color = color_of(result.level)
    seabed_color = SEABED_RGBA
    if result.pair is not None and level_color is not None:
        line_color = severity.rgba(result.level)
        start, end = tuple(result.point_a), tuple(result.point_b)
        items.append(Line(start, end, line_color))
        middle = [(s + e) / 2.0 for s, e in zip(start, end)]
        middle[2] = max(middle[2], middle[2] if arm_top is None else arm_top) + TEXT_LIFT_M
        items.append(Label(tuple(middle), describe(result), severity.text_rgba(result.level)))
        for body in result.pair:
            if body == seabed_name:
                seabed_color = level_color
            elif body in fixed_bodies:
                shape = fixed_bodies[body]
                items.append(FixedBody(body, shape.type, tuple(shape.dimensions),
                                       shape.pose, level_color))
            else:
                items.append(LinkBody(body, level_color))
    if seabed_depth is not None:
        items.append(SeabedPlane(float(seabed_depth), SEABED_SIDE_M, SEABED_THICKNESS_M,
                                 seabed_color))
    return items

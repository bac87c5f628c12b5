"""What the 3D view shows of the health report (raptor_viz/ArmHealth): which links to
draw in a warning colour, and the short text that says why. No ROS.

A flagged joint colours the link it moves (the joint's child) - the part whose drawn
pose cannot be trusted. A stale or lost link colours the whole arm: the pose on screen
is old. An operator who sees a plausible but wrong arm is worse off than one who sees
a warning.
"""
import collections
import math

from raptor_viz.link import health

#: Flags that mean the drawn pose of that link is wrong or unknown (red); others amber.
ERROR_FLAGS = (health.FLAG_OUT_OF_LIMITS | health.FLAG_NOT_FINITE | health.FLAG_FROZEN |
               health.FLAG_SENSOR_FAULT)
RED = (0.95, 0.10, 0.10, 0.85)
AMBER = (1.00, 0.65, 0.00, 0.85)

Highlight = collections.namedtuple("Highlight", "link color text")


def joint_child_links(urdf):
    """joint name -> the link it moves (raptor_viz.model.urdf_model.UrdfModel)."""
    return {name: joint.child for name, joint in urdf.joints.items()}


def moving_links(urdf):
    """Every link that has a visual mesh, for the whole-arm stale overlay."""
    return [name for name, element in urdf.link_elements.items()
            if element.find("visual/geometry/mesh") is not None]


def _value_text(name, value):
    if not math.isfinite(value):
        return "no value"
    return "%.1f mm" % (value * 1000) if name == "jaw" else "%.1f deg" % math.degrees(value)


def highlights(report, urdf):
    """Highlights for a report with fields link_state, last_frame_age, name, position,
    flags (the ArmHealth message or an equivalent). Empty when all is well."""
    children = joint_child_links(urdf)
    result = []
    if report.link_state in (health.LINK_STALE, health.LINK_NO_PORT, health.LINK_NO_DATA):
        state = health.LINK_NAMES[report.link_state].upper()
        text = state if not math.isfinite(report.last_frame_age) else (
            "%s: pose is %.1f s old" % (state, report.last_frame_age))
        return [Highlight(link, AMBER, text if i == 0 else "")
                for i, link in enumerate(moving_links(urdf))]
    for name, value, flags in zip(report.name, report.position, report.flags):
        if not flags or name not in children:
            continue
        color = RED if flags & ERROR_FLAGS else AMBER
        result.append(Highlight(children[name], color, "%s %s: %s" % (
            name, _value_text(name, value), health.describe_flags(flags))))
    return result


Visual = collections.namedtuple("Visual", "filename xyz rpy scale")


def link_visual(urdf, link):
    """The link's mesh visual: file, origin in the link frame, scale; None without one."""
    element = urdf.link_elements[link].find("visual")
    mesh = None if element is None else element.find("geometry/mesh")
    if mesh is None:
        return None
    origin = element.find("origin")

    def vector(attribute, default):
        text = None if origin is None else origin.get(attribute)
        return tuple(float(v) for v in (text or default).split())
    scale = tuple(float(v) for v in (mesh.get("scale") or "1 1 1").split())
    return Visual(mesh.get("filename"), vector("xyz", "0 0 0"), vector("rpy", "0 0 0"), scale)

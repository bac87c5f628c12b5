"""What the 3D view shows of the health report (raptor_viz/ArmHealth): which links to
draw in a warning colour, and the short text that says why. No ROS.

A flagged joint colours the link it moves (the joint's child) - the part whose drawn
pose cannot be trusted. A link that is not ok (stale, lost, no data yet) colours the
whole arm: the pose on screen is old or not yet known. An operator who sees a plausible
but wrong arm is worse off than one who sees a warning. Colours and their meaning come
from the severity table (raptor_viz.link.severity), as on /diagnostics and the console.
"""
import collections
import math

from raptor_viz.link import health, severity
from raptor_viz.model import joints

RED = severity.rgba(severity.ERROR)
AMBER = severity.rgba(severity.WARN)

Highlight = collections.namedtuple("Highlight", "link color text")


def joint_child_links(urdf):
    """joint name -> the link it moves (raptor_viz.model.urdf_model.UrdfModel)."""
    return {name: joint.child for name, joint in urdf.joints.items()}


def moving_links(urdf):
    """Every link that has a visual mesh, for the whole-arm stale overlay."""
    return [name for name, element in urdf.link_elements.items()
            if element.find("visual/geometry/mesh") is not None]


def _value_text(joint, value):
    if not math.isfinite(value):
        return "no value"
    return joint.format(value, ascii_only=True)


def highlights(report, urdf, registry=None):
    """Highlights for a report with fields link_state, last_frame_age, name, position,
    flags (the ArmHealth message or an equivalent). Empty when all is well.
    registry: the joints (model.joints), for units; default the package's."""
    registry = joints.load() if registry is None else registry
    children = joint_child_links(urdf)
    result = []
    link_level = severity.of_link(report.link_state)
    if link_level != severity.OK:
        state = health.LINK_NAMES.get(report.link_state, "link %s" % report.link_state).upper()
        text = state if not math.isfinite(report.last_frame_age) else (
            "%s: pose is %.1f s old" % (state, report.last_frame_age))
        color = severity.rgba(link_level)
        return [Highlight(link, color, text if i == 0 else "")
                for i, link in enumerate(moving_links(urdf))]
    for name, value, flags in zip(report.name, report.position, report.flags):
        if not flags or name not in children or name not in registry:
            continue
        level = severity.of_flags(flags)
        result.append(Highlight(children[name], severity.rgba(level), "%s %s: %s" % (
            name, _value_text(registry[name], value), health.describe_flags(flags))))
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

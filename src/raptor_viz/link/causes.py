"""Why something cannot be shown: one rule, in the operator's words, for every view.

The 3D view, the console and /diagnostics all say why a joint is not measured, and why a
derived figure (the clearance, the preview, the tool trace, the camera overlay) has no
answer, with the functions below, so the same fault reads the same everywhere and the
real cause is named, not a symptom:

- a joint is *not measured* when the newest frame had no usable value for it (NaN,
  infinite, the sensor-fault bit: raptor_viz.link.health); it is not "stale", which
  means no valid frame at all;
- a derived figure blames, in this order: the health reports themselves (their sender
  is silent: nobody can say anything about the arm), the link (no pose at all: stale, no
  port, nothing yet), the node that computes the figure (only when its own reports
  stopped while poses arrive), and the joints it needs that are not measured.

Pure: no ROS, no Qt.
"""
from raptor_viz.link import health

#: Who sends the health reports and the poses.
SERIAL_NODE = "raptor_serial_node"

#: The link states that mean "no pose", with the words for them.
_NO_POSE = {health.LINK_STALE: "link stale", health.LINK_NO_PORT: "no port",
            health.LINK_NO_DATA: "no data yet"}


def format_age(seconds):
    """'3.2 s', or '42 s' from 10 s on (the text then changes once a second)."""
    return "%.1f s" % seconds if seconds < 10.0 else "%.0f s" % seconds


def unusable_cause(flags):
    """Why a joint's value is unusable, from its flags: 'not a number', 'sensor fault',
    both, or 'no usable value' when neither bit says (a sender without causes)."""
    names = [health.FLAG_NAMES[bit] for bit in health.UNUSABLE_CAUSES if flags & bit]
    return ", ".join(names) or "no usable value"


def not_measured(flags):
    """Whether the flags say the joint is not measured now."""
    return bool(int(flags) & health.FLAG_NOT_MEASURED)


def not_measured_text(name, flags, measured_age):
    """'wrist_yaw not measured for 12 s: not a number'; measured_age: s since its last
    usable value (NaN or None: never had one)."""
    if measured_age is None or measured_age != measured_age:
        when = "since start"
    else:
        when = "for %s" % format_age(measured_age)
    return "%s not measured %s: %s" % (name, when, unusable_cause(flags))


def no_answer(what, node=None, health_silent_for=None, link_state=health.LINK_OK,
              pose_age=None, node_silent_for=None, unmeasured=()):
    """Why `what` ('clearance', 'preview' ...) cannot be given, or None when nothing
    stands in its way.

    node: the node that computes it ('raptor_clearance'); health_silent_for: s without a
    health report (None: they arrive); link_state: the last report's; pose_age: s since
    the newest valid pose (None or NaN: unknown); node_silent_for: s without a report of
    the node itself (None: it reports); unmeasured: the joints it needs that are not
    measured, in order.
    """
    if health_silent_for is not None:
        return "%s unknown: no health report for %s (%s silent)" % (
            what, format_age(health_silent_for), SERIAL_NODE)
    if link_state in _NO_POSE:
        age = ("" if pose_age is None or pose_age != pose_age
               else " for %s" % format_age(pose_age))
        return "%s unknown: no pose%s (%s)" % (what, age, _NO_POSE[link_state])
    if node_silent_for is not None:
        return "%s unknown: %s silent for %s" % (what, node or what,
                                                  format_age(node_silent_for))
    if unmeasured:
        return "%s incomplete: %s not measured" % (what, ", ".join(unmeasured))
    return None

"""The stamps and transforms the display gives to tf and takes from it. No ROS.

Four kinds of transform break a tf listener (tf2, under rviz and under tf2_ros's Python
Buffer) for good or for a long time, whoever sent them (test/fuzz_topics.test):

- stamped from 2^31 s on (2038-01-19): tf2's Python binding crashes the process
  (SIGSEGV) at the first lookup that returns such a stamp; and from 2^32 s less its
  cache time on (2106), tf2 throws as it stores it (std::runtime_error "Time is out of
  dual 32-bit range"), which ends the process (SIGABRT). One joint state so stamped,
  put on tf, ended raptor_preview and raptor_tracer, and would end every rviz.
  MAX_STAMP_S is the last second taken.
- stamped far ahead of the clock: tf2 keeps cache_time (10 s) of a frame before its
  newest stamp and drops anything older ("TF_OLD_DATA"), so after one transform stamped
  a day ahead the frame stays where that one put it, for a day, in every listener: the
  arm frozen on the screen. More than AHEAD_S ahead of the receiving node's clock is
  refused. The display's own joint states are stamped on the computer that puts them on
  tf (docs/deployment.md): never ahead of it.
- a translation that is not finite: tf2 refuses NaN and a rotation that is not a unit
  quaternion, but stores an infinite translation, and every pose through that frame is
  then infinite.
- one of the arm's frames under another parent than the URDF's: tf2 keeps one parent
  per frame at a time, and of a frame first heard on /tf_static (tool0, the jaws', the
  camera's) only the newest transform, so one "junk -> tool0" on /tf_static or /tf
  cuts tool0 off the arm in that listener for good: robot_state_publisher sends its
  static transforms once, latched. raptor_tracer's trace stopped growing for the rest
  of a fuzz run (CI45). reparented() says so, given the URDF's parents (parents()).
"""
import math

#: The last stamp (s) tf is given or takes: 2^31 - 1 s, 2038-01-19 03:14:07 UTC.
MAX_STAMP_S = 2 ** 31 - 1
#: A stamp more than this (s) ahead of the receiving node's clock is refused: tf2's
#: cache time, the longest a frame may so be kept from moving.
AHEAD_S = 10.0


def refusal(stamp_s, now_s):
    """None, or why a stamp (s) is not to be put on tf or taken from it at now_s (the
    node's clock, s; 0 or less when it has none yet, as under use_sim_time before the
    first /clock: then only MAX_STAMP_S applies)."""
    if not math.isfinite(stamp_s) or stamp_s > MAX_STAMP_S:
        return ("stamped %.0f s, after 2038-01-19 (2^31 s), which tf cannot take"
                % stamp_s)
    if now_s > 0 and stamp_s - now_s > AHEAD_S:
        return ("stamped %.1f s ahead of this node's clock (more than %g s), which would "
                "hold its frames in tf" % (stamp_s - now_s, AHEAD_S))
    return None


def transform_refusal(stamp_s, now_s, translation, rotation):
    """None, or why a transform (its stamp as for refusal(), translation (x, y, z),
    rotation (x, y, z, w)) is not to be taken into tf."""
    if not all(math.isfinite(v) for v in tuple(translation) + tuple(rotation)):
        return "a translation or rotation that is not finite"
    return refusal(stamp_s, now_s)


def parents(urdf):
    """{child frame: parent frame} of a URDF (model.urdf_model.UrdfModel, or anything
    whose .joints values have .parent and .child; None: {}): the tree tf must keep."""
    if urdf is None:
        return {}
    return {joint.child: joint.parent for joint in urdf.joints.values()}


def reparented(parent, child, tree):
    """None, or why a transform parent -> child is not to be taken into tf: child is one
    of tree's frames (parents()) and parent is not its parent there. A frame tree does
    not hold (the navigation's world -> base_link, another robot's) is not checked."""
    expected = tree.get(str(child).lstrip("/"))
    if expected is None or str(parent).lstrip("/") == expected:
        return None
    return "%s's parent is %s in the URDF, not %s" % (child, expected, parent or "''")

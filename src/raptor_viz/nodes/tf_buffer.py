"""A tf2_ros.Buffer that refuses what would crash or hold it.

Not a node itself: the nodes that listen to tf (raptor_preview, raptor_tracer) make
their buffer here instead of tf2_ros.Buffer().

tf2_ros.TransformListener stores every transform of /tf and /tf_static, whoever sent it.
One stamped from 2038 on ends the listening process at its next lookup or at once, one
stamped far ahead holds its frame, one with an infinite translation makes every pose
through it infinite, one naming an arm frame under another parent than the URDF's cuts
it off the arm for good (display/stamps.py says why; test/fuzz_topics.test found them).
CheckedBuffer refuses those, counts them and says so once per WARNING_PERIOD; tf2 itself
still refuses (and logs) the rest it cannot take: NaN, a rotation that is not a unit
quaternion, an empty or self-referring frame.
"""
import threading

import rospy
import tf2_ros

from raptor_viz.display import stamps

WARNING_PERIOD = 10.0   # s between repeats of the warning


class CheckedBuffer(tf2_ros.Buffer):
    """tf2_ros.Buffer's arguments; clock: () -> s, the node's rospy time; urdf: the
    model.urdf_model.UrdfModel whose frames are taken under their own parent only
    (display.stamps.parents; None: any parent)."""

    def __init__(self, *args, clock=None, urdf=None, **kwargs):
        tf2_ros.Buffer.__init__(self, *args, **kwargs)
        self.clock = rospy.get_time if clock is None else clock
        self.tree = stamps.parents(urdf)
        self.refused = 0
        self.refused_lock = threading.Lock()

    def set_transform(self, transform, authority):
        if self.take(transform, authority):
            return tf2_ros.Buffer.set_transform(self, transform, authority)
        return False

    def set_transform_static(self, transform, authority):
        if self.take(transform, authority):
            return tf2_ros.Buffer.set_transform_static(self, transform, authority)
        return False

    def take(self, transform, authority):
        t, r = transform.transform.translation, transform.transform.rotation
        reason = (stamps.transform_refusal(transform.header.stamp.to_sec(), self.clock(),
                                           (t.x, t.y, t.z), (r.x, r.y, r.z, r.w))
                  or stamps.reparented(transform.header.frame_id, transform.child_frame_id,
                                       self.tree))
        if reason is None:
            return True
        with self.refused_lock:
            self.refused += 1
            refused = self.refused
        rospy.logwarn_throttle(WARNING_PERIOD, "%s: tf %s -> %s from %s refused: %s (%d "
                               "refused so far)" % (rospy.get_name(), transform.header.frame_id,
                                                    transform.child_frame_id, authority,
                                                    reason, refused))
        return False

"""/tf for the nodes that look it up at their own rate: the newest message of each
publisher, decoded only when asked.

tf2_ros.TransformListener decodes every message of /tf in Python and stores each of its
transforms: at 500 joint states a second that kept raptor_tracer, which looks tool0 up 30
times a second, at 9.5 % of a core (issue 21, docs/performance.md). Here /tf arrives raw
(rospy.AnyMsg): a callback keeps the newest bytes of each publisher, and take() decodes
those. A message a newer one of the same publisher replaced before anyone asked is never
decoded, nor needed: lookups at the newest time (rospy.Time(0)) see the same tree.
/tf_static is taken whole, as TransformListener takes it (latched, rare).

NewestTf: the raw store, for a node that reads stamps (raptor_watch, of /tf and, with
message_class JointState, of raptor: 100 decodes a second were half its time, issue 21).
NewestTfListener:
NewestTf feeding a tf2 buffer (nodes.tf_buffer.CheckedBuffer) before each lookup
(raptor_tracer, raptor_preview). A message that cannot be decoded is counted, said once
per WARNING_PERIOD on the log, and dropped: it never ends a thread.
"""
import threading
import time

import rospy
import tf2_ros
from tf2_msgs.msg import TFMessage

WARNING_PERIOD = 10.0    # s between repeats of the warning about undecodable messages
MAX_PUBLISHERS = 64      # newest messages kept at most (a flood of callers cannot grow it)
POLL_S = 0.01            # s between tries of a lookup that waits for its transform


class NewestTf(object):
    """Subscribes `topic` raw; take() -> [(publisher, message)], each publisher's newest
    since the last take(), decoded as message_class (TFMessage)."""

    def __init__(self, topic="/tf", subscribe=True, message_class=TFMessage):
        self.topic, self.message_class = topic, message_class
        self.lock = threading.Lock()
        self.newest = {}          # caller id -> raw bytes of its newest message
        self.undecodable = 0
        if subscribe:
            rospy.Subscriber(topic, rospy.AnyMsg, self.on_raw, queue_size=1)

    def on_raw(self, message):
        header = getattr(message, "_connection_header", None) or {}
        caller = header.get("callerid", "?")
        with self.lock:
            if caller not in self.newest and len(self.newest) >= MAX_PUBLISHERS:
                self.newest.pop(next(iter(self.newest)))
            self.newest[caller] = message._buff

    def take(self):
        with self.lock:
            pending, self.newest = self.newest, {}
        decoded = []
        for caller, raw in pending.items():
            message = self.message_class()
            try:
                message.deserialize(raw)
            except Exception as error:   # genpy raises several kinds; none may end us
                with self.lock:
                    self.undecodable += 1
                    count = self.undecodable
                rospy.logwarn_throttle(WARNING_PERIOD, "%s: a %s message from %s could not "
                                       "be decoded (%s): dropped (%d so far)"
                                       % (rospy.get_name(), self.topic, caller, error,
                                          count))
                continue
            decoded.append((caller, message))
        return decoded


class NewestTfListener(object):
    """In place of tf2_ros.TransformListener(buffer): lookup() puts the newest /tf of
    each publisher into buffer first; /tf_static goes in as it comes."""

    def __init__(self, buffer, subscribe=True):
        self.buffer = buffer
        self.tf = NewestTf(subscribe=subscribe)
        if subscribe:
            rospy.Subscriber("/tf_static", TFMessage, self.on_static, queue_size=100)

    def on_static(self, message):
        caller = (getattr(message, "_connection_header", None) or {}).get("callerid", "?")
        for transform in message.transforms:
            self.buffer.set_transform_static(transform, caller)

    def refresh(self):
        for caller, message in self.tf.take():
            for transform in message.transforms:
                self.buffer.set_transform(transform, caller)

    def lookup(self, target, source, timeout_s=0.0, clock=time.monotonic, sleep=time.sleep):
        """buffer.lookup_transform(target, source, newest) once the newest /tf is in;
        waits up to timeout_s for a transform not there yet, taking /tf as it comes.
        Raises what lookup_transform raises."""
        deadline = clock() + timeout_s
        while True:
            self.refresh()
            try:
                return self.buffer.lookup_transform(target, source, rospy.Time(0))
            except tf2_ros.TransformException:
                if clock() >= deadline:
                    raise
            sleep(POLL_S)

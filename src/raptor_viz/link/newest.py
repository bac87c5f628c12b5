"""The newest of a stream, at most `rate_hz` times a second, never held back longer
than one period.

raptor_serial_node publishes every frame on raptor (500 to 1,818 a second) for those
that record or plot it, and the newest of them on raptor/latest (100 Hz) for those that
only show or check the pose now (raptor_state_publisher, so tf; raptor_clearance,
raptor_watch, the preview).
In rospy each subscriber of a topic costs its publisher a queue hand-off, a wake-up of a
writer thread and a send per message: three subscribers at 500 frames/s took the node
from 12 to 20 % of a core (issue 21, docs/performance.md).

What is held back is always the newest item, sent once its period is up: the caller asks
due() by wait_s() at the latest (raptor_serial_node bounds its port read by it), so after
the last frame of a burst the topic is at most one period behind, never a frame older
than the newest. Without that bound a frame held for a fraction of a period waited for
the next frame's read and was replaced by it: at 100 frames/s into 100 Hz only 84 frames
a second got through (issue 21).
"""
import math


class NewestThrottle(object):
    """offer(item, now) for each new item; due(now) between them. Both return the item
    to send now, or None. Times in seconds on one clock."""

    def __init__(self, rate_hz):
        if not (isinstance(rate_hz, (int, float)) and math.isfinite(rate_hz) and rate_hz > 0):
            raise ValueError("rate_hz must be a positive number, not %r" % (rate_hz,))
        self.period = 1.0 / float(rate_hz)
        self.pending = None
        self.sent_at = -math.inf

    def offer(self, item, now):
        """The newest item: sent now if a period has passed since the last one, else
        kept (replacing any older one kept)."""
        if now - self.sent_at >= self.period or now < self.sent_at:   # or the clock went back
            self.pending = None
            self.sent_at = now
            return item
        self.pending = item
        return None

    def wait_s(self, now):
        """Seconds until the item held is due (0: now); inf when none is held."""
        if self.pending is None:
            return math.inf
        return max(0.0, self.sent_at + self.period - now)

    def due(self, now):
        """The item kept, once its period is up; else None."""
        if self.pending is None or (self.sent_at <= now < self.sent_at + self.period):
            return None
        item, self.pending = self.pending, None
        self.sent_at = now
        return item

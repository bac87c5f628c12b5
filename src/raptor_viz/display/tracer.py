"""The end-effector tracer of thesis chapter 6: the path of tool0 over the last N seconds.

Kept as a time-windowed list of points; points closer than min_step to the previous
one are skipped, so an arm at rest does not grow the line strip. interrupt() ends the
current stretch: the next point starts a new one, and nothing is drawn between them
(where the arm went meanwhile is not known, so no line says it went straight).
"""
import collections
import math


class Trace(object):

    def __init__(self, window_s=10.0, min_step_m=0.002):
        self.window_s = window_s
        self.min_step_m = min_step_m
        self._points = collections.deque()   # (t, (x, y, z), starts a stretch)
        self._interrupted = False

    def add(self, t, point):
        """Adds the tip at time t (s); False when it is not added. A time or coordinate
        that is not finite (tf composes a 1e308 m offset into inf: test/fuzz_topics.test)
        is not: nothing could draw it, every line to it would be lost, and it would stay
        for the whole window; the stretch ends there, as at a gap."""
        if not (math.isfinite(t) and all(math.isfinite(v) for v in point)):
            self.interrupt()
            return False
        if (self._points and not self._interrupted
                and math.dist(self._points[-1][1], point) < self.min_step_m):
            self._forget_before(t - self.window_s)
            return False
        self._points.append((t, tuple(point), self._interrupted or not self._points))
        self._interrupted = False
        self._forget_before(t - self.window_s)
        return True

    def interrupt(self):
        """The next point added does not join the ones before it."""
        if self._points:
            self._interrupted = True

    def _forget_before(self, t):
        while self._points and self._points[0][0] < t:
            self._points.popleft()

    def points(self):
        return [p for _, p, _ in self._points]

    def segments(self):
        """The line pieces to draw, [(a, b), ...]: consecutive points of one stretch."""
        result = []
        previous = None
        for _, point, starts in self._points:
            if previous is not None and not starts:
                result.append((previous, point))
            previous = point
        return result

    def clear(self):
        self._points.clear()
        self._interrupted = False

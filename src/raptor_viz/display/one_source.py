"""One source of joint states: the nodes that take /raptor follow one publisher at a
time (issue 20: a second one's poses interleaved with the arm's). No ROS.

The first source heard is followed until it has been silent window_s; a source heard
meanwhile is counted and left out. A respawned or replaced source is followed once the
old one is silent. status() says, for /diagnostics, whether two send at once.
"""
import time

from raptor_viz.link import severity

#: A publisher heard within this long (s) is a source now; the followed one is given up
#: for another after it has been silent this long too.
WINDOW_S = 1.0
#: Sources remembered at most (a publisher of random node names grows nothing).
MAX_SOURCES = 100


class OneSource(object):
    """topic: the joint states' topic, for the status's words."""

    def __init__(self, topic, window_s=WINDOW_S, wall=time.monotonic):
        self.topic = topic
        self.window_s = window_s
        self.wall = wall
        self.sources = {}        # caller id -> wall time of its last joint state
        self.followed = None
        self.ignored = 0         # joint states of another source, left out

    def follows(self, caller):
        """Whether this caller's joint state is to be used (call once per message)."""
        now = self.wall()
        if len(self.sources) >= MAX_SOURCES and caller not in self.sources:
            self.sources = {c: t for c, t in self.sources.items()
                            if now - t <= self.window_s}
        self.sources[caller] = now
        followed_at = self.sources.get(self.followed)
        if followed_at is None or (caller != self.followed
                                   and now - followed_at > self.window_s):
            self.followed = caller
        if caller != self.followed:
            self.ignored += 1
            return False
        return True

    def status(self, what):
        """(level, message) for /diagnostics: ERROR while two publishers send at once,
        naming both and the one `what` ('tf', 'the clearance') follows."""
        now = self.wall()
        active = sorted(c for c, t in self.sources.items() if now - t <= self.window_s)
        others = [c for c in active if c != self.followed]
        if others:
            return severity.ERROR, ("two sources on %s: %s and %s; %s follows %s only"
                                    % (self.topic, self.followed, ", ".join(others), what,
                                       self.followed))
        if self.followed is not None:
            return severity.OK, "one source on %s: %s" % (self.topic, self.followed)
        return severity.OK, "no joint state on %s yet" % self.topic

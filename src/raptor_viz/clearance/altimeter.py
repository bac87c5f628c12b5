"""The altimeter's ranges (sensor_msgs/Range), judged before one places the seabed
(raptor_clearance; docs/clearance.md, "The seabed"). No ROS here: the node hands in the
message's fields, so pytest checks every rule without a message or a master.

A range is used only if it comes from the altimeter and its numbers make sense. Otherwise
it is ignored, never taken as a seabed at a limit or anywhere else, and counted by its
reason (the node's "Seabed" diagnostics; one log line per reason per log period):

  FRAME    header.frame_id is not the altimeter's frame (the vehicle file's
           altimeter.frame_id; with none given the frame is not checked): another
           sensor's range, or one mounted elsewhere, would put the seabed in the wrong
           place.
  LIMITS   min_range or max_range is not a finite number, min_range is negative, or it
           is above max_range. A NaN limit made both comparisons with the range false,
           so every range passed; a negative min_range let a negative range through,
           which puts the seabed above the altimeter: a false contact.
  NO_ECHO  the range is not finite, or outside [min_range, max_range]: REP-117's
           "nothing detected" (-inf too close, +inf or beyond max_range too far).

They are checked in that order: a range of another frame is not judged further, and a
range is judged against its limits only when they make sense.
"""
import collections
import math

FRAME = "frame"
LIMITS = "limits"
NO_ECHO = "no echo"
#: Each reason and how the diagnostics name its count.
REASONS = collections.OrderedDict([
    (NO_ECHO, "Ranges ignored (not finite or outside min..max)"),
    (FRAME, "Ranges ignored (not in the altimeter's frame)"),
    (LIMITS, "Ranges ignored (min_range or max_range not finite, negative or crossed)"),
])

Verdict = collections.namedtuple("Verdict", "range_m reason text")
Verdict.__doc__ = """range_m: the range to use (m), or None; reason: None, or one of
REASONS why it is ignored; text: what is wrong with it, e.g. "range 0.05 is outside its
[0.1, 50] (nothing detected)"."""


def judge(range_m, min_range, max_range, frame_id, expected_frame=None):
    """The Verdict on one range (the Range's range, min_range, max_range and
    header.frame_id); expected_frame: the altimeter's frame, or None (not checked)."""
    if expected_frame is not None and frame_id != expected_frame:
        return Verdict(None, FRAME, "frame %r is not the altimeter's %r (the vehicle file's "
                                    "altimeter.frame_id)" % (frame_id, expected_frame))
    for name, value in (("min_range", min_range), ("max_range", max_range)):
        if not math.isfinite(value):
            return Verdict(None, LIMITS, "%s %r is not a finite number" % (name, value))
    if min_range < 0:
        return Verdict(None, LIMITS, "min_range %g is negative: a range is a distance"
                       % min_range)
    if min_range > max_range:
        return Verdict(None, LIMITS, "min_range %g is above max_range %g"
                       % (min_range, max_range))
    if not math.isfinite(range_m):
        return Verdict(None, NO_ECHO, "range %r is not finite (nothing detected)" % range_m)
    if not min_range <= range_m <= max_range:
        return Verdict(None, NO_ECHO, "range %g is outside its [%g, %g] (nothing detected)"
                       % (range_m, min_range, max_range))
    return Verdict(float(range_m), None, "")


class RangeFilter(object):
    """judge() with the counts of what it ignored, by reason, and when to log it: at most
    once per log_period_s per reason (the clock is the caller's, any monotonic s).
    Not thread-safe: the node calls it under its lock."""

    def __init__(self, expected_frame=None, log_period_s=10.0):
        self.expected_frame = expected_frame
        self.log_period_s = float(log_period_s)
        self.ignored = collections.OrderedDict((reason, 0) for reason in REASONS)
        self.last_ignored = None        # the text of the newest range ignored
        self.logged_at = {}             # reason -> when it was last logged

    def judge(self, range_m, min_range, max_range, frame_id):
        verdict = judge(range_m, min_range, max_range, frame_id, self.expected_frame)
        if verdict.reason is not None:
            self.ignored[verdict.reason] += 1
            self.last_ignored = verdict.text
        return verdict

    def due(self, reason, now):
        """True if a line about `reason` may be logged at `now` (and notes it was)."""
        last = self.logged_at.get(reason)
        if last is not None and now - last < self.log_period_s:
            return False
        self.logged_at[reason] = now
        return True

    def frame_text(self):
        """The frame checked, as the diagnostics show it."""
        if self.expected_frame is None:
            return "not checked (the vehicle file gives no altimeter.frame_id)"
        return self.expected_frame

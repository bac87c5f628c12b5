"""Signal health of the arm's joint values (thesis 7.2: "detect obvious errors").

Pure logic, no ROS: raptor_serial_node feeds every decoded frame in and publishes what
comes out. The rules follow the project's standards:

- a value outside its joint's limits is passed on as measured and flagged, never clamped;
- a frame with a non-finite value is never shown as a pose (publishable is False);
- a link without valid frames for stale_periods periods is reported stale; nothing here
  ever re-stamps an old value.

Times: host times (s, monotonic or ROS time) decide staleness and freezing; device times
(us, from the frame) decide jump speeds, so host scheduling jitter cannot fake a jump.
"""
import collections
import math

FLAG_OUT_OF_LIMITS = 1
FLAG_FROZEN = 2
FLAG_JUMP = 4
FLAG_SENSOR_FAULT = 8
FLAG_NOT_FINITE = 16
FLAG_STALE = 32

FLAG_NAMES = collections.OrderedDict([
    (FLAG_OUT_OF_LIMITS, "out of limits"), (FLAG_FROZEN, "frozen"), (FLAG_JUMP, "jump"),
    (FLAG_SENSOR_FAULT, "sensor fault"), (FLAG_NOT_FINITE, "not a number"),
    (FLAG_STALE, "stale")])

LINK_NO_DATA = 0   # nothing valid received yet
LINK_OK = 1
LINK_STALE = 2     # valid frames stopped arriving
LINK_NO_PORT = 3   # the port is missing or closed (set by the node)
LINK_NAMES = {LINK_NO_DATA: "no data", LINK_OK: "ok", LINK_STALE: "stale",
              LINK_NO_PORT: "no port"}

Thresholds = collections.namedtuple(
    "Thresholds", "stale_periods stale_min_s nominal_rate_hz frozen_after_s "
                  "limit_tolerance_rad limit_tolerance_m jump_factor flag_hold_s")

#: The threshold that says how far beyond a limit still counts as noise, per joint kind.
LIMIT_TOLERANCE = {"revolute": "limit_tolerance_rad", "prismatic": "limit_tolerance_m"}

#: How many recent frame intervals the period estimate uses (its median).
PERIOD_WINDOW = 64


def thresholds_from_yaml(document):
    return Thresholds(**{field: float(document["health"][field])
                         for field in Thresholds._fields})


def describe_flags(flags):
    return ", ".join(name for bit, name in FLAG_NAMES.items() if flags & bit) or "ok"


class _Joint(object):
    """What the monitor remembers of one joint."""

    def __init__(self, name, limit, tolerance):
        self.name = name
        self.lower, self.upper = limit.lower, limit.upper
        self.velocity_limit = limit.velocity
        self.tolerance = tolerance
        self.value = None              # last value as measured
        self.changed_at = None         # host time its value last changed
        self.event_flags = 0           # flags raised by events (jumps), held a while
        self.event_until = -math.inf
        self.state_flags = 0           # flags of the last frame's own value

    def margin(self):
        """Distance to the nearest limit (negative outside); NaN without a finite value."""
        if self.value is None or not math.isfinite(self.value):
            return math.nan
        return min(self.value - self.lower, self.upper - self.value)


class HealthMonitor(object):
    """Per-joint and link checks over a stream of frames."""

    def __init__(self, registry, thresholds):
        """registry: the joints in frame order, with their limits (model.joints)."""
        self.thresholds = thresholds
        self.joints = [_Joint(joint.name, joint.limit,
                              getattr(thresholds, LIMIT_TOLERANCE[joint.kind]))
                       for joint in registry.values()]
        self.frames = 0            # decoded frames, shown or not
        self.dropped = 0           # frames missing from the sequence numbers
        self.last_sequence = None
        self.last_device_us = None
        self.last_frame_at = None  # host time of the last frame that could be shown
        self._intervals = collections.deque(maxlen=PERIOD_WINDOW)
        self._arrivals = collections.deque()
        self.port_open = True

    # -- frames -----------------------------------------------------------------------

    def update(self, host_time, sequence, device_time_us, positions, status):
        """Takes one decoded, calibrated frame. Returns True if it may be shown as a pose.

        Only such frames keep the link fresh: while a joint reads NaN the last pose on
        screen ages, and the link goes stale like it would without frames.
        """
        if self.last_sequence is not None:
            self.dropped += (sequence - self.last_sequence - 1) % 65536
        device_dt = (None if self.last_device_us is None
                     else (device_time_us - self.last_device_us) * 1e-6)
        publishable = True
        for joint, value, bits in zip(self.joints, positions, status):
            publishable &= self._update_joint(joint, host_time, device_dt, value, bits)
        self.last_sequence = sequence
        self.last_device_us = device_time_us
        self.frames += 1
        if publishable:
            if self.last_frame_at is not None:
                self._intervals.append(host_time - self.last_frame_at)
            self.last_frame_at = host_time
            self._arrivals.append(host_time)
        return publishable

    def _update_joint(self, joint, now, device_dt, value, bits):
        flags = FLAG_SENSOR_FAULT if bits & 0x01 else 0
        if not math.isfinite(value):
            joint.state_flags = flags | FLAG_NOT_FINITE
            joint.value = value
            joint.changed_at = now
            return False
        if value < joint.lower - joint.tolerance or value > joint.upper + joint.tolerance:
            flags |= FLAG_OUT_OF_LIMITS
        previous = joint.value
        if previous is not None and math.isfinite(previous) and device_dt and device_dt > 0:
            if abs(value - previous) / device_dt > self.thresholds.jump_factor * joint.velocity_limit:
                joint.event_flags |= FLAG_JUMP
                joint.event_until = now + self.thresholds.flag_hold_s
        if previous is None or value != previous:   # bit-identical means "not changed"
            joint.changed_at = now
        joint.value = value
        joint.state_flags = flags
        return True

    # -- queries ----------------------------------------------------------------------

    def period(self):
        """Expected frame period (s): the median of recent intervals, else nominal."""
        if len(self._intervals) < 8:
            return 1.0 / self.thresholds.nominal_rate_hz
        ordered = sorted(self._intervals)
        return ordered[len(ordered) // 2]

    def stale_after(self):
        return max(self.thresholds.stale_periods * self.period(), self.thresholds.stale_min_s)

    def link_state(self, now):
        if not self.port_open:
            return LINK_NO_PORT
        if self.last_frame_at is None:
            return LINK_NO_DATA
        if now - self.last_frame_at > self.stale_after():
            return LINK_STALE
        return LINK_OK

    def frame_rate(self, now, window=1.0):
        """Valid frames per second over the last `window` seconds."""
        while self._arrivals and self._arrivals[0] < now - window:
            self._arrivals.popleft()
        return len(self._arrivals) / window

    def state(self, now):
        """(link state, tuple of every joint's flags): what a status message must follow
        without delay, cheaper than a snapshot."""
        link = self.link_state(now)
        return link, tuple(self.joint_flags(now, link))

    def joint_flags(self, now, link_state=None):
        """Current flags of every joint, in order."""
        if link_state is None:
            link_state = self.link_state(now)
        link_stale = link_state in (LINK_STALE, LINK_NO_PORT)
        result = []
        for joint in self.joints:
            flags = joint.state_flags
            if now < joint.event_until:
                flags |= joint.event_flags
            else:
                joint.event_flags = 0
            if self._is_frozen(joint, now):
                flags |= FLAG_FROZEN
            if link_stale:
                flags |= FLAG_STALE
            result.append(flags)
        return result

    def _is_frozen(self, joint, now):
        """Unchanged for frozen_after_s while another joint changed within that time."""
        if joint.changed_at is None or joint.state_flags & FLAG_NOT_FINITE:
            return False
        window_start = now - self.thresholds.frozen_after_s
        if joint.changed_at > window_start:
            return False
        return any(other is not joint and other.changed_at is not None
                   and other.changed_at > window_start for other in self.joints)

    def snapshot(self, now):
        """Everything the status topic and /diagnostics show, as plain data."""
        link_state = self.link_state(now)
        flags = self.joint_flags(now, link_state)
        return {
            "link_state": link_state,
            "frame_rate": self.frame_rate(now),
            "frames": self.frames,
            "dropped": self.dropped,
            "last_frame_age": (math.nan if self.last_frame_at is None
                               else now - self.last_frame_at),
            "joints": [{
                "name": joint.name,
                "position": math.nan if joint.value is None else joint.value,
                "flags": joint_flags,
                "margin": joint.margin(),
                "unchanged_for": (math.nan if joint.changed_at is None
                                  else now - joint.changed_at),
            } for joint, joint_flags in zip(self.joints, flags)],
        }

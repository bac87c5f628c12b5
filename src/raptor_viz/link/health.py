"""Signal health of the arm's joint values (thesis 7.2: "detect obvious errors").

Pure logic, no ROS: raptor_serial_node feeds every decoded frame in (and every command
frame of the master arm, when the electronics send them) and publishes what comes out.
The rules (docs/health.md says when each flag rises and clears):

- a value outside its joint's limits is passed on as measured and flagged, never clamped;
  a joint without position limits (joint_limits.yaml has_position_limits: false, the
  continuous wrist rotate) is never out of them, and its steps count modulo a turn;
- per-joint validity: a joint whose value in a frame is unusable (NaN, infinite, or its
  sensor-fault bit set) is *not measured* in that frame (FLAG_NOT_MEASURED, with the cause
  in its own flag); the frame's other joints are still measured and shown (update()
  returns which joints are usable). A not-measured value is never shown as a pose, and
  the joint's last usable value is never passed off as a new one;
- every frame is judged: a flag raised by one frame (not a number, the sensor-fault bit,
  out of limits, a jump) stays up at least flag_hold_s, so that a one-frame fault is seen
  by every reader, however rarely it looks;
- a jump is a step that the joint's velocity limit, its sensor's resolution and noise
  (sensors.yaml) cannot explain; a jump that is not undone by a step back is an offset,
  flagged until the operator acknowledges it;
- a frozen sensor: for a sensor that dithers at rest, a reading bit-identical for
  frozen_after_s; for one that holds its reading at rest, only when the master arm's
  command moved while the reading did not (without commands it cannot be told from a
  joint at rest, and is not claimed);
- the link is stale when the newest valid frame (one with at least one usable joint) is
  older than max(stale_periods frame periods, stale_delivery_factor times the link's
  normal gap between deliveries, stale_min_s); nothing here ever re-stamps an old value.

Times: host times (s, monotonic or ROS time) decide staleness, holds and freezing;
device times (us, from the frame) decide jump speeds and the frame period, so host
scheduling and bursty delivery cannot fake a jump or a short period.
"""
import collections
import math
import typing

from raptor_viz.model import data_files, validation
from raptor_viz.model.data_errors import DataFileError

FLAG_OUT_OF_LIMITS = 1
FLAG_FROZEN = 2
FLAG_JUMP = 4
FLAG_SENSOR_FAULT = 8
FLAG_NOT_FINITE = 16
FLAG_STALE = 32
FLAG_OFFSET = 64
FLAG_NOT_MEASURED = 128

FLAG_NAMES = collections.OrderedDict([
    (FLAG_OUT_OF_LIMITS, "out of limits"), (FLAG_FROZEN, "frozen"), (FLAG_JUMP, "jump"),
    (FLAG_SENSOR_FAULT, "sensor fault"), (FLAG_NOT_FINITE, "not a number"),
    (FLAG_STALE, "stale"), (FLAG_OFFSET, "jumped, not back"),
    (FLAG_NOT_MEASURED, "not measured")])

#: The flags that say why a joint is not measured, in the order they are named.
UNUSABLE_CAUSES = (FLAG_NOT_FINITE, FLAG_SENSOR_FAULT)
#: The sensor-fault bit of a frame's per-joint status byte (docs/protocol.md).
STATUS_SENSOR_FAULT = 0x01

LINK_NO_DATA = 0   # nothing valid received yet
LINK_OK = 1
LINK_STALE = 2     # valid frames stopped arriving
LINK_NO_PORT = 3   # the port is missing or closed (set by the node)
LINK_NAMES = {LINK_NO_DATA: "no data", LINK_OK: "ok", LINK_STALE: "stale",
              LINK_NO_PORT: "no port"}

Thresholds = collections.namedtuple(
    "Thresholds", "stale_periods stale_min_s stale_delivery_factor nominal_rate_hz "
                  "frozen_after_s command_move_lsb command_timeout_s limit_tolerance_rad "
                  "limit_tolerance_m jump_factor flag_hold_s")

SensorModel = collections.namedtuple("SensorModel", "lsb noise_lsb at_rest")
SensorModel.__doc__ = """One joint's position sensor: lsb (rad; jaw: m), noise_lsb (the
noise, +- steps) and at_rest ("dithers" or "holds")."""

#: The threshold that says how far beyond a limit still counts as noise, per joint kind.
LIMIT_TOLERANCE = {"revolute": "limit_tolerance_rad", "prismatic": "limit_tolerance_m"}

#: How many recent device-time frame intervals the period estimate uses (its median).
PERIOD_WINDOW = 64
#: How many recent gaps between deliveries the delivery estimate uses, and its quantile.
DELIVERY_WINDOW = 512
DELIVERY_QUANTILE = 0.98
#: Frames this close together on the host arrived in one delivery (one read).
SAME_DELIVERY_S = 0.001
#: Longer gaps between deliveries are silences, not a link's rhythm: no healthy link
#: hands over its frames less often than 4 times a second. Until the rhythm is learned
#: (MIN_DELIVERIES gaps), the link is given this long before it counts as stale.
DELIVERY_GAP_MAX_S = 0.25
MIN_DELIVERIES = 16
#: The delivery estimate is recomputed after this many new gaps (it sorts its window).
DELIVERY_REESTIMATE = 32
#: Flags raised by single frames, held for flag_hold_s.
EVENT_FLAGS = (FLAG_OUT_OF_LIMITS, FLAG_JUMP, FLAG_SENSOR_FAULT, FLAG_NOT_FINITE)


#: A bad health.yaml or sensors.yaml (the name this module used before there was one
#: error type for every data file).
ConfigError = DataFileError

AT_REST = validation.AT_REST


def _label(name, where):
    return where or data_files.shown_path(data_files.config_path(name))


def thresholds_from_yaml(document, where=None):
    """Thresholds of a parsed health.yaml, after checking it (where: how an error names
    the file; default the package's)."""
    validation.validate("health.yaml", document, _label("health.yaml", where))
    section = document["health"]
    return Thresholds(**{field: float(section[field]) for field in Thresholds._fields})


def sensors_from_yaml(document, registry, where=None):
    """name -> SensorModel for every joint of the registry, from a parsed sensors.yaml
    after checking it."""
    kinds = collections.OrderedDict((name, joint.kind) for name, joint in registry.items())
    validation.validate("sensors.yaml", document, _label("sensors.yaml", where), kinds)
    section = document["sensors"]
    return collections.OrderedDict(
        (name, SensorModel(float(section[name]["lsb"]), float(section[name]["noise_lsb"]),
                           section[name]["at_rest"])) for name in registry)


def describe_flags(flags):
    return ", ".join(name for bit, name in FLAG_NAMES.items() if flags & bit) or "ok"


def _quantile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


# The snapshot's records are NamedTuples, like the other records here: they are built
# at most once per status check (STATUS_CHECK_S, and at /diagnostics' rate), never per
# frame, but a NamedTuple costs a third of a frozen dataclass to build, and it runs on
# the Noetic check's Python 3.8 as written.
class JointSnapshot(typing.NamedTuple):
    """One joint in a LinkSnapshot, as of its `now`."""
    name: str
    position: float         # the newest reading as measured, usable or not; NaN: none yet
    flags: int              # FLAG_* bits
    margin: float           # to the nearest limit (negative outside); NaN: not measured
    unchanged_for: float    # s the value has been bit-identical; NaN: not measured
    measured_age: float     # s since its last usable value; NaN: none yet
    events: int             # flags raised since start
    tracking_error: float   # command minus measured value; NaN: no recent command


class LinkSnapshot(typing.NamedTuple):
    """Everything the status topic and /diagnostics show (HealthMonitor.snapshot)."""
    link_state: int         # LINK_*
    frame_rate: float       # valid frames/s over the last second
    frames: int             # decoded frames, shown or not
    dropped: int            # frames missing from the sequence numbers
    restarts: int           # times the interface's device time went back
    stale_after: float      # s: the age of the newest valid pose at which the link is stale
    last_frame_age: float   # s since the newest valid frame; NaN: none yet
    joints: typing.Tuple[JointSnapshot, ...]   # in frame order


class _Joint(object):
    """What the monitor remembers of one joint."""

    def __init__(self, name, limit, tolerance, sensor, turns=False):
        self.name = name
        # A joint that turns without limits (continuous) has them at -inf, +inf: no value
        # is out of them, and its reading may wrap at +-pi (turns).
        self.lower, self.upper = limit.lower, limit.upper
        self.turns = turns
        self.velocity_limit = limit.velocity
        self.tolerance = tolerance
        self.sensor = sensor
        #: what sensor noise and quantisation can add to a step between two frames
        self.step_allowance = (2.0 * sensor.noise_lsb + 1.0) * sensor.lsb
        self.value = None              # last usable value, as measured (never clamped)
        self.value_device_us = None    # device time of that value (jump speeds)
        self.reading = None            # the newest frame's value, usable or not
        self.measured = False          # whether the newest frame's value was usable
        self.measured_at = None        # host time of the last usable value
        self.changed_at = None         # host time its value last changed
        self.held_until = {bit: -math.inf for bit in EVENT_FLAGS}
        self.offset = None             # (value before the jump, its step) until undone
        self.commands = collections.deque()   # (host time, value) over frozen_after_s
        self.events = 0                # flags raised since start
        self.reported = 0              # flags of the last joint_flags(), for events

    def margin(self):
        """Distance to the nearest limit (negative outside); NaN while not measured."""
        if not self.measured:
            return math.nan
        return min(self.value - self.lower, self.upper - self.value)


class HealthMonitor(object):
    """Per-joint and link checks over a stream of frames."""

    def __init__(self, registry, thresholds, sensors):
        """registry: the joints in frame order, with their limits (model.joints);
        sensors: name -> SensorModel (sensors_from_yaml)."""
        self.thresholds = thresholds
        self.joints = [_Joint(joint.name, joint.limit,
                              getattr(thresholds, LIMIT_TOLERANCE[joint.kind]),
                              sensors[joint.name], turns=not joint.has_position_limits)
                       for joint in registry.values()]
        self.frames = 0            # decoded frames, shown or not
        self.dropped = 0           # frames missing from the sequence numbers
        self.restarts = 0          # the interface started again: its device time went back
        self.last_sequence = None
        self.last_device_us = None
        self.last_frame_at = None  # host time of the newest frame that could be shown
        self._device_intervals = collections.deque(maxlen=PERIOD_WINDOW)
        self._period_estimate = None
        self._delivery_gaps = collections.deque(maxlen=DELIVERY_WINDOW)
        self._delivery_gap_estimate = None
        self._new_gaps = 0
        self._arrivals = collections.deque()
        self.port_open = True
        self._worst_link = None                   # since take_worst_link()
        self._worst_flags = [0] * len(self.joints)  # since take_worst_flags()

    # -- frames -----------------------------------------------------------------------

    def update(self, host_time, sequence, device_time_us, positions, status):
        """Takes one decoded, calibrated frame. Returns one bool per joint: whether its
        value may be shown as measured (finite, no sensor-fault bit). A frame without
        any usable value is not a pose at all.

        Only frames with a usable value keep the link fresh: while every joint reads NaN
        the last pose on screen ages, and the link goes stale as it would without frames.
        One joint's fault leaves the others live.
        """
        device_dt = (None if self.last_device_us is None
                     else (device_time_us - self.last_device_us) * 1e-6)
        # The device time (64 bits of microseconds) never wraps: when it goes back, the
        # interface electronics started again, numbering from anew. That is no gap: its
        # distance in sequence numbers counted some 64,000 frames lost.
        if device_dt is not None and device_dt < 0:
            self.restarts += 1
        elif self.last_sequence is not None:
            self.dropped += (sequence - self.last_sequence - 1) % 65536
        usable = tuple(self._update_joint(joint, host_time, device_time_us, value, bits)
                       for joint, value, bits in zip(self.joints, positions, status))
        if device_dt is not None and device_dt > 0:
            frames_apart = (sequence - self.last_sequence) % 65536 or 1
            self._device_intervals.append(device_dt / frames_apart)
            self._period_estimate = None
        self.last_sequence = sequence
        self.last_device_us = device_time_us
        self.frames += 1
        if any(usable):
            self._note_delivery(host_time)
            self.last_frame_at = host_time
            self._arrivals.append(host_time)
        return usable

    def _note_delivery(self, host_time):
        """Gaps between deliveries of valid frames, leaving out silences (a silence is
        not the link's normal rhythm)."""
        if self.last_frame_at is None:
            return
        gap = host_time - self.last_frame_at
        if SAME_DELIVERY_S < gap <= DELIVERY_GAP_MAX_S:
            self._delivery_gaps.append(gap)
            self._new_gaps += 1
            if self._new_gaps >= DELIVERY_REESTIMATE or len(self._delivery_gaps) <= 64:
                self._delivery_gap_estimate = None

    def _update_joint(self, joint, now, device_us, value, bits):
        """Judges one joint's value in a frame; returns whether it is usable."""
        hold = now + self.thresholds.flag_hold_s
        joint.reading = value
        finite = math.isfinite(value)
        if bits & STATUS_SENSOR_FAULT:
            joint.held_until[FLAG_SENSOR_FAULT] = hold
        if not finite:
            joint.held_until[FLAG_NOT_FINITE] = hold
        if not finite or bits & STATUS_SENSOR_FAULT:
            joint.measured = False
            return False
        if value < joint.lower - joint.tolerance or value > joint.upper + joint.tolerance:
            joint.held_until[FLAG_OUT_OF_LIMITS] = hold
        previous = joint.value
        # The step is judged over the device time since this joint's last usable value,
        # so a value after a spell without one is not taken for a jump.
        device_dt = (None if joint.value_device_us is None
                     else (device_us - joint.value_device_us) * 1e-6)
        if previous is not None and device_dt and device_dt > 0:
            step = value - previous
            if joint.turns:   # a reading that wraps from +pi to -pi moved a little, not 2 pi
                step = math.remainder(step, 2.0 * math.pi)
            plausible = (self.thresholds.jump_factor * joint.velocity_limit * device_dt
                         + joint.step_allowance)
            if abs(step) > plausible:
                joint.held_until[FLAG_JUMP] = hold
                self._track_offset(joint, previous, step)
        # bit-identical means "not changed"; a value after a spell without one is new
        if previous is None or value != previous or not joint.measured:
            joint.changed_at = now
        joint.value = value
        joint.value_device_us = device_us
        joint.measured = True
        joint.measured_at = now
        return True

    @staticmethod
    def _track_offset(joint, previous, step):
        """A jump opens an offset; a jump back that undoes at least half of it closes it
        (a one-frame spike). What stays is flagged until acknowledged."""
        if joint.offset is None:
            joint.offset = (previous, step)
            return
        opened = joint.offset[1]
        if step * opened < 0 and abs(step) >= 0.5 * abs(opened):
            joint.offset = None

    def command(self, host_time, positions):
        """The master arm's commanded joint values, in frame order (NaN: none)."""
        window_start = host_time - self.thresholds.frozen_after_s
        for joint, value in zip(self.joints, positions):
            if not math.isfinite(value):
                continue
            joint.commands.append((host_time, value))
            while joint.commands and joint.commands[0][0] < window_start:
                joint.commands.popleft()

    def acknowledge(self):
        """The operator has seen the offsets: clears them. Returns the joints cleared."""
        cleared = [joint.name for joint in self.joints if joint.offset is not None]
        for joint in self.joints:
            joint.offset = None
            joint.held_until[FLAG_JUMP] = -math.inf
        return cleared

    # -- queries ----------------------------------------------------------------------

    def period(self):
        """Frame period (s): the median of recent device-time intervals, else nominal."""
        if len(self._device_intervals) < 8:
            return 1.0 / self.thresholds.nominal_rate_hz
        if self._period_estimate is None:   # cached: stale_after() is asked every frame
            self._period_estimate = _quantile(self._device_intervals, 0.5)
        return self._period_estimate

    def delivery_gap(self):
        """The link's normal longest gap between deliveries (s): a high quantile of the
        recent ones; None until there are MIN_DELIVERIES."""
        if len(self._delivery_gaps) < MIN_DELIVERIES:
            return None
        if self._delivery_gap_estimate is None:
            self._delivery_gap_estimate = _quantile(self._delivery_gaps, DELIVERY_QUANTILE)
            self._new_gaps = 0
        return self._delivery_gap_estimate

    def stale_after(self):
        """The age of the newest valid pose at which the link is stale (s)."""
        t = self.thresholds
        gap = self.delivery_gap()
        rhythm = DELIVERY_GAP_MAX_S if gap is None else t.stale_delivery_factor * gap
        return max(t.stale_periods * self.period(), rhythm, t.stale_min_s)

    def link_state(self, now):
        if not self.port_open:
            state = LINK_NO_PORT
        elif self.last_frame_at is None:
            state = LINK_NO_DATA
        elif now - self.last_frame_at > self.stale_after():
            state = LINK_STALE
        else:
            state = LINK_OK
        if self._worst_link is None or _LINK_RANK[state] > _LINK_RANK[self._worst_link]:
            self._worst_link = state
        return state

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
        for index, joint in enumerate(self.joints):
            flags = 0
            for bit, until in joint.held_until.items():
                if now < until:
                    flags |= bit
            if joint.reading is not None and not math.isfinite(joint.reading):
                flags |= FLAG_NOT_FINITE
            if joint.reading is not None and not joint.measured:
                flags |= FLAG_NOT_MEASURED
            if joint.offset is not None:
                flags |= FLAG_OFFSET
            if self._is_frozen(joint, now):
                flags |= FLAG_FROZEN
            if link_stale:
                flags |= FLAG_STALE
            joint.events += bin(flags & ~joint.reported & ~FLAG_STALE).count("1")
            joint.reported = flags
            self._worst_flags[index] |= flags
            result.append(flags)
        return result

    def _is_frozen(self, joint, now):
        if joint.changed_at is None or not joint.measured:
            return False
        window_start = now - self.thresholds.frozen_after_s
        if joint.changed_at > window_start:
            return False
        if joint.sensor.at_rest == "dithers":
            return True
        # holds: frozen only if the master arm commanded a move that the reading missed
        if self._last_command(joint, now) is None:
            return False
        commands = [v for t, v in joint.commands if t >= window_start]
        return (max(commands) - min(commands)
                > self.thresholds.command_move_lsb * joint.sensor.lsb)

    def _last_command(self, joint, now):
        """The newest commanded value, None when there is none within command_timeout_s."""
        if not joint.commands or now - joint.commands[-1][0] > self.thresholds.command_timeout_s:
            return None
        return joint.commands[-1][1]

    def tracking_error(self, joint, now):
        """Command minus measured value; NaN without a recent command or a value."""
        command = self._last_command(joint, now)
        if command is None or not joint.measured:
            return math.nan
        return command - joint.value

    def take_worst_link(self, now):
        """The most serious link state since the last call (for /diagnostics at 1 Hz,
        which would miss a short stale spell)."""
        current = self.link_state(now)
        worst, self._worst_link = self._worst_link, current
        return worst

    def take_worst_flags(self, index, now):
        """Every flag a joint had since the last call for it, with its current ones."""
        current = self.joint_flags(now)[index]
        worst, self._worst_flags[index] = self._worst_flags[index], current
        return worst

    def snapshot(self, now):
        """Everything the status topic and /diagnostics show: a LinkSnapshot."""
        link_state = self.link_state(now)
        flags = self.joint_flags(now, link_state)
        return LinkSnapshot(
            link_state=link_state,
            frame_rate=self.frame_rate(now),
            frames=self.frames,
            dropped=self.dropped,
            restarts=self.restarts,
            stale_after=self.stale_after(),
            last_frame_age=(math.nan if self.last_frame_at is None
                            else now - self.last_frame_at),
            joints=tuple(JointSnapshot(
                name=joint.name,
                position=math.nan if joint.reading is None else joint.reading,
                flags=joint_flags,
                margin=joint.margin(),
                unchanged_for=(math.nan if joint.changed_at is None or not joint.measured
                               else now - joint.changed_at),
                measured_age=(math.nan if joint.measured_at is None
                              else now - joint.measured_at),
                events=joint.events,
                tracking_error=self.tracking_error(joint, now),
            ) for joint, joint_flags in zip(self.joints, flags)))


#: How serious each link state is, for "the worst since": no port and stale worst.
_LINK_RANK = {LINK_OK: 0, LINK_NO_DATA: 1, LINK_STALE: 2, LINK_NO_PORT: 3}

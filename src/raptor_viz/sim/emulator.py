"""The arm emulator's frames and faults (no ROS, no I/O): what to send, and when.

The emulator stands in for the arm's interface electronics (docs/protocol.md). It sends
two streams, moving the arm through the thesis's chapter 6 motions:

- the master arm's command (command frames): the motion at device time t, exactly (as
  float32), at command_rate frames/s, each sent just before the telemetry frame of its
  slot; none with command_rate None, as older electronics would;
- the slave arm's telemetry (telemetry frames), at a fixed rate: the slave follows the
  command `lag` seconds late, so its frame at t holds the motion at t - lag (at the
  start, the motion at 0), as its sensors read it: with small gaussian noise (the
  default), exactly (noise=False), or through one of raptor_viz.sim.sensors' models.

With a miscalibration, both send raw = (q - offset) / (sign * scale) per joint: what a
node calibrated with those entries (link.settings.apply) turns back into q.

It injects the faults the display must survive or report: on the slave's telemetry, on
the arm's motion (the operator's error: the master commands it, the slave follows `lag`
late, both streams carry it; health sees no jump, docs/clearance.md) and on the master's
command. What each kind does, with its size: fault_kinds() (`raptor_emulator --help`
prints it).

T and D are seconds from the start. Frames are planned on a fixed schedule of device
time, so what every frame carries is known exactly (Command, the log of one slot).
"""
import collections
import math
import random
import re
import struct

from raptor_viz.link import protocol, settings
from raptor_viz.model import joints
from raptor_viz.sim import motions, sensors

Fault = collections.namedtuple("Fault", "kind start duration joint")
#: What one telemetry slot sent (the --log-commands record): the telemetry frame's
#: sequence, device time, positions (as sent: raw, float32) and whether it went out
#: intact; the kinds of the faults in force; master: the MasterCommand of each command
#: frame sent with it (usually one).
Command = collections.namedtuple("Command",
                                 "sequence device_time_us positions sent faults master")
#: One command frame of the master arm: its own sequence, device time, the commanded
#: values as sent (raw, float32) and whether it was sent.
MasterCommand = collections.namedtuple("MasterCommand",
                                       "sequence device_time_us positions sent")
Output = collections.namedtuple("Output", "data command")

#: Faults of the slave's readings, and of the master's command, that name a joint.
SLAVE_KINDS_WITH_JOINT = ("freeze", "limit", "nan", "sensor", "jump")
COMMAND_KINDS_WITH_JOINT = ("cmdnan",)
KINDS_WITH_JOINT = SLAVE_KINDS_WITH_JOINT + COMMAND_KINDS_WITH_JOINT
#: Faults that drive the whole arm into a contact pose (POSE_FAULT_TARGETS).
POSE_KINDS = ("vehicle", "self")
KINDS = KINDS_WITH_JOINT + ("garbage", "badcrc", "drop", "close", "cmddrop") + POSE_KINDS
#: START and DURATION: seconds, ASCII decimals (re.ASCII: no other scripts' digits).
SECONDS = r"\d+(?:\.\d*)?|\.\d+"
FAULT_PATTERN = re.compile(r"(?P<kind>[a-z]+)@(?P<start>%s)(\+(?P<duration>%s))?"
                           r"(:(?P<joint>[a-z_]+))?" % (SECONDS, SECONDS), re.ASCII)
GARBAGE_BURST_BYTES = 64
#: How long the slave takes to follow the master's command (s): a hydraulic arm's lag.
DEFAULT_LAG_S = 0.1
#: Per joint kind (raptor_viz.model.joints), SI units:
#: sensor noise (standard deviation): a real sensor's reading is never bit-identical for
#: long, which is what tells a frozen sensor from a joint at rest (health.py);
NOISE = {"revolute": 2e-5, "prismatic": 2e-6}
#: how far beyond its upper limit a `limit` fault puts the joint (10 deg, 20 mm);
OVER_LIMIT = {"revolute": math.radians(10.0), "prismatic": 0.020}
#: the step of a `jump` fault (0.5 rad, 50 mm).
JUMP = {"revolute": 0.5, "prismatic": 0.050}
#: The contact poses of the pose faults: the joints that differ from the zero pose (rad;
#: every other arm joint goes to 0, the jaw keeps its motion). The poses are the ones
#: docs/clearance.md and the clearance tests find in contact (test_clearance_node.py's
#: CONTACT_VEHICLE and CONTACT_SELF): shoulder elevation -120 deg (its lower limit) and
#: wrist pitch +50 deg put the jaws into the porch; wrist pitch -20 deg with the forearm
#: folded puts the gripper into the turret.
POSE_FAULT_TARGETS = {
    "vehicle": {"shoulder_elevation": math.radians(-120.0), "wrist_pitch": math.radians(50.0)},
    "self": {"wrist_pitch": math.radians(-20.0)},
}
#: The pose faults move each joint at no more than this fraction of its velocity limit
#: (joint_limits.yaml): an operator's fast move, never a step the health checks' jump
#: test would flag (docs/health.md).
POSE_FAULT_SPEED_FRACTION = 0.9
#: Slots the command frames are planned in: a hair of tolerance for k * rate ratios.
_EPSILON = 1e-9


def fault_kinds():
    """(syntax, what it does) of each fault kind, grouped as they act (the slave's
    telemetry, the arm's motion, the master's command), the sizes from OVER_LIMIT and
    JUMP: what `raptor_emulator --help` lists."""
    over = "%g deg (jaw: %g mm)" % (math.degrees(OVER_LIMIT["revolute"]),
                                     1000.0 * OVER_LIMIT["prismatic"])
    step = "%g rad (jaw: %g mm)" % (JUMP["revolute"], 1000.0 * JUMP["prismatic"])
    return [
        ("garbage@T[+D]", "random bytes: a burst at T (D s of noise: one burst per frame)"),
        ("badcrc@T+D", "telemetry frames with a wrong CRC"),
        ("drop@T+D", "telemetry frames not sent (their sequence numbers are skipped)"),
        ("freeze@T+D:JOINT", "the joint's reading held bit-identical (the slave's value at T)"),
        ("limit@T+D:JOINT", "the joint read %s beyond its upper limit (refused for a joint "
                            "without position limits)" % over),
        ("nan@T+D:JOINT", "the joint's reading NaN"),
        ("sensor@T+D:JOINT", "the joint's sensor-fault status bit set"),
        ("jump@T+D:JOINT", "the joint's reading stepped by %s" % step),
        ("close@T+D", "the port closed at T and opened again after D s (USB unplug): no "
                      "frames of either kind"),
        ("vehicle@T+D", "the arm driven from its pose at T into the vehicle (the jaws into "
                        "the tool porch of vehicle generic_workclass), held, and driven "
                        "back into the motion by T+D"),
        ("self@T+D", "the same into itself (the gripper pitched into the turret)"),
        ("cmddrop@T+D", "command frames not sent (their sequence numbers are skipped)"),
        ("cmdnan@T+D:JOINT", "the joint's commanded value NaN"),
    ]


def parse_fault(text, registry=None):
    """'freeze@2.5+1.0:wrist_pitch' -> Fault; ValueError with the reason otherwise.
    registry: the joints the fault may name (default: the package's, joints.load())."""
    if registry is None:
        registry = joints.load()
    match = FAULT_PATTERN.fullmatch(text)
    if not match or match.group("kind") not in KINDS:
        raise ValueError("bad fault %r: use KIND@START[+DURATION][:JOINT], KIND one of %s"
                         % (text, ", ".join(KINDS)))
    kind, joint = match.group("kind"), match.group("joint")
    if (kind in KINDS_WITH_JOINT) != (joint is not None):
        raise ValueError("fault %r: %s" % (text, "needs :JOINT" if kind in KINDS_WITH_JOINT
                                           else "takes no joint"))
    if joint is not None and joint not in registry:
        raise ValueError("fault %r: unknown joint %r" % (text, joint))
    duration = float(match.group("duration") or 0.0)
    if kind not in ("garbage",) and duration <= 0:
        raise ValueError("fault %r needs +DURATION" % text)
    fault = Fault(kind, float(match.group("start")), duration, joint)
    check_fault(fault, registry, text)
    return fault


def pose_fault_target(kind, registry):
    """name -> value of the contact pose of a pose fault, for the registry's arm joints
    (the revolute ones): POSE_FAULT_TARGETS over the zero pose."""
    target = {name: 0.0 for name in registry.of_kind("revolute")}
    target.update(POSE_FAULT_TARGETS[kind])
    return target


def pose_fault_ramp_s(kind, registry):
    """Seconds a pose fault takes to reach its pose, and to return from it: from the
    farthest value of each joint's range, at POSE_FAULT_SPEED_FRACTION of its velocity
    limit. Fixed whatever the pose at T, so that the pose is reached at T + this (plus
    the slave's lag) and a checker knows when."""
    ramp = 0.0
    for name, value in pose_fault_target(kind, registry).items():
        lower, upper = registry[name].motion_range
        farthest = max(abs(value - lower), abs(upper - value))
        ramp = max(ramp, farthest / (POSE_FAULT_SPEED_FRACTION * registry[name].velocity))
    return ramp


def check_fault(fault, registry, text=None):
    """ValueError unless the fault can be injected on the registry's joints: a `limit`
    fault puts a joint beyond its upper limit, which a joint without position limits
    (has_position_limits: false, a continuous wrist rotate) does not have."""
    if fault.kind in POSE_KINDS:
        for name, value in POSE_FAULT_TARGETS[fault.kind].items():
            if name not in registry or not (registry[name].lower <= value
                                            <= registry[name].upper):
                raise ValueError("fault %r: its pose puts %s at %g rad, outside its limits"
                                 % (text or fault.kind, name, value))
        ramp = pose_fault_ramp_s(fault.kind, registry)
        if fault.duration <= 2 * ramp:
            raise ValueError("fault %r: +DURATION must exceed %.2f s: %.2f s to reach the "
                             "pose and as long to return, at %g of the velocity limits"
                             % (text or "%s@%g+%g" % fault[:3], 2 * ramp, ramp,
                                POSE_FAULT_SPEED_FRACTION))
    if fault.kind == "limit" and fault.joint in registry \
            and not registry[fault.joint].has_position_limits:
        raise ValueError("fault %r: %s has no position limits to exceed "
                         "(has_position_limits: false in joint_limits.yaml)"
                         % (text or "%s@%g+%g:%s" % fault, fault.joint))


def parse_miscalibration(text, registry):
    """'joint:sign:scale:offset[,...]' -> a Calibration per joint of the registry, in
    frame order (identity for the joints not named); offset in rad (prismatic: m).
    ValueError naming the bad part otherwise."""
    result = [settings.Calibration(1, 1.0, 0.0)] * len(registry)
    named = set()
    for part in text.split(","):
        fields = part.strip().split(":")
        if len(fields) != 4:
            raise ValueError("bad miscalibration %r: use joint:sign:scale:offset" % part)
        name, sign, scale, offset = fields
        if name not in registry:
            raise ValueError("bad miscalibration %r: unknown joint %r (one of %s)"
                             % (part, name, ", ".join(registry)))
        if name in named:
            raise ValueError("bad miscalibration %r: %s is named twice" % (part, name))
        named.add(name)
        if sign.strip() not in ("1", "+1", "-1"):
            raise ValueError("bad miscalibration %r: sign must be +1 or -1, not %r"
                             % (part, sign))
        try:
            scale, offset = ascii_float(scale), ascii_float(offset)
        except ValueError:
            raise ValueError("bad miscalibration %r: scale and offset must be numbers"
                             % part) from None
        calibration = settings.Calibration(int(sign), scale, offset)
        try:
            check_calibration(calibration)
        except ValueError as error:
            raise ValueError("bad miscalibration %r: %s" % (part, error)) from None
        result[registry.index(name)] = calibration
    return result


def ascii_float(text):
    """float() of a number typed in ASCII: float() itself also takes "1_0" and other
    scripts' digits, which nobody means as a number (NaN and inf pass here; the callers
    refuse them)."""
    text = text.strip()
    if not text.isascii() or "_" in text:
        raise ValueError("not a number: %r" % text)
    return float(text)


def check_calibration(calibration):
    """ValueError unless raw = (q - offset) / (sign * scale) can be sent."""
    sign, scale, offset = calibration
    if sign not in (1, -1):
        raise ValueError("sign must be +1 or -1, not %r" % (sign,))
    if not math.isfinite(scale) or scale == 0:
        raise ValueError("scale must be finite and not 0, not %r" % (scale,))
    if not math.isfinite(offset):
        raise ValueError("offset must be finite, not %r" % (offset,))


class Emulator(object):
    """Plans slot k of a stream: the command frames sampled since slot k - 1, then the
    telemetry frame k (sequence k mod 2^16, device time k / rate)."""

    def __init__(self, rate, motion_name, registry, faults=(), seed=0, noise=True,
                 lag=DEFAULT_LAG_S, command_rate=None, sensor=None, miscalibration=None):
        """registry: the joints and their limits (raptor_viz.model.joints.load());
        lag: s the slave follows the command late; command_rate: command frames per
        second (None: none, the default of callers that read only telemetry; the
        raptor_emulator command sends one per telemetry frame); sensor: None (gaussian
        noise if `noise`, else exact) or a kind of raptor_viz.sim.sensors (KINDS),
        applied to the slave's readings; miscalibration: None (identity) or a
        link.settings.Calibration per joint, in frame order."""
        self.rate = float(rate)
        self.joints = registry
        self.trajectory = motions.motion(motion_name, registry)
        self.faults = list(faults)
        for fault in self.faults:      # parsed against another registry, maybe
            check_fault(fault, registry)
        posed = sorted((f for f in self.faults if f.kind in POSE_KINDS), key=lambda f: f.start)
        for first, second in zip(posed, posed[1:]):
            if second.start < first.start + first.duration:
                raise ValueError("faults %s@%g and %s@%g overlap: the arm cannot be driven "
                                 "into two poses at once" % (first.kind, first.start,
                                                             second.kind, second.start))
        self.random = random.Random(seed)
        self.noise = noise
        self.lag = float(lag)
        if not (math.isfinite(self.lag) and self.lag >= 0):
            raise ValueError("lag must be a finite number of seconds >= 0, not %r" % lag)
        self.command_rate = None if command_rate is None else float(command_rate)
        if self.command_rate is not None and not (math.isfinite(self.command_rate)
                                                  and self.command_rate > 0):
            raise ValueError("command_rate must be positive, not %r" % command_rate)
        self.sensors = None if sensor is None else sensors.Sensors(sensor, registry, seed)
        if miscalibration is not None:
            miscalibration = list(miscalibration)
            if len(miscalibration) != len(registry):
                raise ValueError("miscalibration needs %d entries (one per joint, in frame "
                                 "order), not %d" % (len(registry), len(miscalibration)))
            for joint, calibration in zip(registry.values(), miscalibration):
                try:
                    check_calibration(calibration)
                except ValueError as error:
                    raise ValueError("miscalibration of %s: %s" % (joint.name, error)) from None
        self.miscalibration = miscalibration

    def device_time_us(self, k):
        return int(round(k * 1e6 / self.rate))

    def command_time_us(self, j):
        return int(round(j * 1e6 / self.command_rate))

    def active(self, t):
        """Faults in force at t; a garbage burst without duration lasts one frame slot."""
        slot = 1.0 / self.rate
        return [f for f in self.faults if f.start <= t < f.start + max(f.duration, slot)]

    def motion(self, t):
        """The seven joint values the master commands at device time t (s), in frame
        order: the motion, or a pose fault in force driving the arm off it."""
        q = self.normal_motion(t)
        for fault in self.active(t):
            if fault.kind in POSE_KINDS:
                q = self._posed(fault, t, q)
        return q

    def _posed(self, fault, t, q):
        """q with the arm joints on the pose fault's path at t: straight from the
        motion's pose at its start to the contact pose within the ramp, held, and
        straight back to the motion's pose at its end within the last ramp."""
        ramp = pose_fault_ramp_s(fault.kind, self.joints)
        target = pose_fault_target(fault.kind, self.joints)
        end = fault.start + fault.duration
        if t < fault.start + ramp:
            other, share = self.normal_motion(fault.start), (t - fault.start) / ramp
        elif t > end - ramp:
            other, share = self.normal_motion(end), (end - t) / ramp
        else:
            other, share = q, 1.0
        q = list(q)
        for name, value in target.items():
            i = self.joints[name].index
            q[i] = other[i] + (value - other[i]) * share
        return q

    def normal_motion(self, t):
        """The seven joint values of the motion at device time t (s), in frame order:
        the arm joints follow the motion, the jaw opens and closes."""
        return motions.full_pose(self.trajectory, self.joints, t)

    def commanded(self, t):
        """What the master arm commands at t: the motion at t."""
        return self.motion(t)

    def slave(self, t):
        """Where the slave arm is at t: the motion `lag` earlier (before the lag is
        over, where the motion starts)."""
        return self.motion(max(0.0, t - self.lag))

    def commands_in(self, k):
        """The command frames j sent with telemetry slot k: those sampled in
        ((k - 1) / rate, k / rate], so that frames go out in device-time order."""
        if self.command_rate is None or k < 0:
            return range(0)
        ratio = self.command_rate / self.rate
        first = 0 if k == 0 else math.floor((k - 1) * ratio + _EPSILON) + 1
        return range(first, math.floor(k * ratio + _EPSILON) + 1)

    def raw(self, q):
        """The values sent for joint values q: through the miscalibration, if any."""
        if self.miscalibration is None:
            return list(q)
        return [(v - c.offset) / (c.sign * c.scale) for v, c in zip(q, self.miscalibration)]

    def _with_faults(self, q, active):
        status = [0] * 7
        for fault in active:
            if fault.kind not in SLAVE_KINDS_WITH_JOINT:
                continue
            joint = self.joints[fault.joint]
            i = joint.index
            if fault.kind == "freeze":
                q[i] = self.slave(fault.start)[i]
            elif fault.kind == "limit":
                q[i] = joint.upper + OVER_LIMIT[joint.kind]
            elif fault.kind == "nan":
                q[i] = float("nan")
            elif fault.kind == "sensor":
                status[i] |= protocol.STATUS_SENSOR_FAULT
            elif fault.kind == "jump":
                q[i] += JUMP[joint.kind]
        return q, status

    def _master(self, j, closed):
        """(wire bytes, MasterCommand) of command frame j."""
        t = j / self.command_rate
        q = self.commanded(t)
        dropped = closed
        for fault in self.active(t):
            if fault.kind == "cmdnan":
                q[self.joints[fault.joint].index] = float("nan")
            elif fault.kind == "cmddrop":
                dropped = True
        q = [as_float32(v) for v in self.raw(q)]
        sequence = j % 65536      # dropped frames still use up their numbers
        time_us = self.command_time_us(j)
        data = b"" if dropped else protocol.encode_command(sequence, time_us, q)
        return data, MasterCommand(sequence, time_us, q, not dropped)

    def frame(self, k):
        """Output for slot k: its bytes (maybe none) and what it sent (Command)."""
        t = k / self.rate
        active = self.active(t)
        kinds = {f.kind for f in active}
        closed = "close" in kinds
        master, data = [], b""
        for j in self.commands_in(k):
            command_data, command = self._master(j, closed)
            data += command_data
            master.append(command)
        q = self.slave(t)
        if self.sensors is not None:
            q = self.sensors.read(q)
        elif self.noise:
            q = [v + self.random.gauss(0.0, NOISE[joint.kind])
                 for joint, v in zip(self.joints.values(), q)]
        q, status = self._with_faults(q, active)
        # What the arm sends is float32: record the values as they go on the wire.
        q = [as_float32(v) for v in self.raw(q)]
        sequence = k % 65536      # dropped frames still use up their numbers
        sent = "drop" not in kinds and not closed
        if sent:
            telemetry = protocol.encode_telemetry(sequence, self.device_time_us(k), q, status)
            if "badcrc" in kinds:
                telemetry = corrupt_crc(telemetry)
            data += telemetry
        if "garbage" in kinds:
            noise = bytes(self.random.randrange(1, 256) for _ in range(GARBAGE_BURST_BYTES))
            data = noise + b"\x00" + data
        return Output(data, Command(sequence, self.device_time_us(k), q,
                                    sent and "badcrc" not in kinds, sorted(kinds), master))

    def port_closed(self, t):
        """Whether a close fault holds the port closed at t."""
        return any(f.kind == "close" for f in self.active(t))


def as_float32(value):
    """The value as the frame's float32 carries it."""
    return struct.unpack("<f", struct.pack("<f", value))[0]


def corrupt_crc(wire_frame):
    """The same frame with its CRC's first byte flipped."""
    frame = protocol.cobs_decode(wire_frame[:-1])
    broken = frame[:-4] + bytes([frame[-4] ^ 0xFF]) + frame[-3:]
    return protocol.cobs_encode(broken) + b"\x00"

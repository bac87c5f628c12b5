"""The arm emulator's frames and faults (no ROS, no I/O): what to send, and when.

The emulator stands in for the arm's interface electronics: it sends our telemetry
frames (docs/protocol.md) at a fixed rate, moving the arm through the thesis's chapter 6
motions, and injects the faults the display must survive or report:

  garbage@T[+D]           random bytes: a burst at T (D s of noise: one burst per frame)
  badcrc@T+D              frames with a wrong CRC
  drop@T+D                frames not sent (their sequence numbers are skipped)
  freeze@T+D:JOINT        the joint's value held bit-identical
  limit@T+D:JOINT         the joint 10 deg (jaw: 20 mm) beyond its upper limit
  nan@T+D:JOINT           the joint's value NaN
  sensor@T+D:JOINT        the joint's sensor-fault status bit set
  jump@T+D:JOINT          the joint's value stepped by 0.5 rad (jaw: 50 mm)
  close@T+D               the port closed at T and opened again after D s (USB unplug)

T and D are seconds from the start. Frames are planned on a fixed schedule of device
time, so the commanded angle of every frame is known exactly (Command).
"""
import collections
import math
import random
import re
import struct

from raptor_viz.link import protocol
from raptor_viz.model import joints, kinematics
from raptor_viz.sim import motions

Fault = collections.namedtuple("Fault", "kind start duration joint")
Command = collections.namedtuple("Command", "sequence device_time_us positions sent faults")
Output = collections.namedtuple("Output", "data command")

KINDS_WITH_JOINT = ("freeze", "limit", "nan", "sensor", "jump")
KINDS = KINDS_WITH_JOINT + ("garbage", "badcrc", "drop", "close")
FAULT_PATTERN = re.compile(r"^(?P<kind>[a-z]+)@(?P<start>[0-9.]+)(\+(?P<duration>[0-9.]+))?"
                           r"(:(?P<joint>[a-z_]+))?$")
GARBAGE_BURST_BYTES = 64
#: The jaw opens and closes slowly so that it is seen to be live (not in chapter 6).
JAW_PERIOD_S = 8.0
#: Per joint kind (raptor_viz.model.joints), SI units:
#: sensor noise (standard deviation): a real sensor's reading is never bit-identical for
#: long, which is what tells a frozen sensor from a joint at rest (health.py);
NOISE = {"revolute": 2e-5, "prismatic": 2e-6}
#: how far beyond its upper limit a `limit` fault puts the joint (10 deg, 20 mm);
OVER_LIMIT = {"revolute": math.radians(10.0), "prismatic": 0.020}
#: the step of a `jump` fault (0.5 rad, 50 mm).
JUMP = {"revolute": 0.5, "prismatic": 0.050}


def parse_fault(text):
    """'freeze@2.5+1.0:wrist_pitch' -> Fault; ValueError with the reason otherwise."""
    match = FAULT_PATTERN.match(text)
    if not match or match.group("kind") not in KINDS:
        raise ValueError("bad fault %r: use KIND@START[+DURATION][:JOINT], KIND one of %s"
                         % (text, ", ".join(KINDS)))
    kind, joint = match.group("kind"), match.group("joint")
    if (kind in KINDS_WITH_JOINT) != (joint is not None):
        raise ValueError("fault %r: %s" % (text, "needs :JOINT" if kind in KINDS_WITH_JOINT
                                           else "takes no joint"))
    if joint is not None and joint not in joints.load():
        raise ValueError("fault %r: unknown joint %r" % (text, joint))
    duration = float(match.group("duration") or 0.0)
    if kind not in ("garbage",) and duration <= 0:
        raise ValueError("fault %r needs +DURATION" % text)
    return Fault(kind, float(match.group("start")), duration, joint)


class Emulator(object):
    """Plans frame k (sequence k mod 2^16, device time k / rate) of a stream."""

    def __init__(self, rate, motion_name, registry, faults=(), seed=0, noise=True):
        """registry: the joints and their limits (raptor_viz.model.joints.load())."""
        self.rate = float(rate)
        self.joints = registry
        self.trajectory = motions.motion(motion_name, registry)
        self.faults = list(faults)
        self.random = random.Random(seed)
        self.noise = noise

    def device_time_us(self, k):
        return int(round(k * 1e6 / self.rate))

    def active(self, t):
        """Faults in force at t; a garbage burst without duration lasts one frame slot."""
        slot = 1.0 / self.rate
        return [f for f in self.faults if f.start <= t < f.start + max(f.duration, slot)]

    def commanded(self, t):
        """The seven joint values the arm is at, at device time t (s), in frame order:
        the arm joints follow the motion, the jaw opens and closes."""
        arm = dict(zip(kinematics.ARM_JOINTS, self.trajectory(t)))
        opening = 0.5 - 0.5 * math.cos(2 * math.pi * t / JAW_PERIOD_S)
        return [arm[joint.name] if joint.name in arm
                else joint.lower + (joint.upper - joint.lower) * opening
                for joint in self.joints.values()]

    def _with_faults(self, q, active):
        status = [0] * 7
        for fault in active:
            if fault.joint is None:
                continue
            joint = self.joints[fault.joint]
            i = joint.index
            if fault.kind == "freeze":
                q[i] = self.commanded(fault.start)[i]
            elif fault.kind == "limit":
                q[i] = joint.upper + OVER_LIMIT[joint.kind]
            elif fault.kind == "nan":
                q[i] = float("nan")
            elif fault.kind == "sensor":
                status[i] |= protocol.STATUS_SENSOR_FAULT
            elif fault.kind == "jump":
                q[i] += JUMP[joint.kind]
        return q, status

    def frame(self, k):
        """Output for frame slot k: its bytes (maybe none) and what it commanded."""
        t = k / self.rate
        active = self.active(t)
        kinds = {f.kind for f in active}
        q = self.commanded(t)
        if self.noise:
            q = [v + self.random.gauss(0.0, NOISE[joint.kind])
                 for joint, v in zip(self.joints.values(), q)]
        q, status = self._with_faults(q, active)
        # What the arm sends is float32: record the command as it goes on the wire.
        q = [as_float32(v) for v in q]
        sequence = k % 65536      # dropped frames still use up their numbers
        data = b""
        sent = "drop" not in kinds and "close" not in kinds
        if sent:
            data = protocol.encode_telemetry(sequence, self.device_time_us(k), q, status)
            if "badcrc" in kinds:
                data = corrupt_crc(data)
        if "garbage" in kinds:
            noise = bytes(self.random.randrange(1, 256) for _ in range(GARBAGE_BURST_BYTES))
            data = noise + b"\x00" + data
        return Output(data, Command(sequence, self.device_time_us(k), q,
                                    sent and "badcrc" not in kinds, sorted(kinds)))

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

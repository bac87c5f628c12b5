"""The test motions of thesis chapter 6, as joint vectors over time (no ROS).

Used by raptor_sim_publisher (JointState straight onto /raptor, like Code 5.7) and by
the arm emulator, so that both move the arm the same way.

The thesis swept each joint "with one cycle every third second" (6.1) and Code 5.7 turns
the azimuth at up to 2.4 rad/s. Both are faster than the arm's velocity limits
(joint_limits.yaml, 1 rad/s), so a health check would rightly call them jumps. The
"chapter6" programme therefore stretches each sweep to stay within the limits and blends
smoothly from one test to the next; "code_5_7" and "sweep:<joint>" keep the thesis's
speed.
"""
import math
import random

from raptor_viz.model import joints, kinematics

#: Chapter 6 sets the elbow to 90 deg while these joints sweep (6.2, 6.4, 6.5). Wrist
#: rotate too: at the folded zero pose its 200 mm jaw carrier hits the shoulder from about
#: +-30 deg of rotation (test/clearance/test_thesis_facts.py), and the thesis's 6.x
#: sweeps are done with the elbow at 90 deg.
ELBOW_AT_90_FOR = ("shoulder_elevation", "wrist_pitch", "wrist_yaw", "wrist_rotate")
#: One cycle every third second (6.1).
SWEEP_PERIOD_S = 3.0
#: The programme's motions peak at this fraction of each joint's velocity limit.
SPEED_MARGIN = 0.8
#: The programme's order: 6.1-6.5 one joint at a time (wrist rotate added), then 6.6;
#: that is the arm joints' order, base to tool.
PROGRAMME_SWEEPS = kinematics.ARM_JOINTS
CYCLES_PER_SWEEP = 2
#: OperatorMotion: peak speed of an arm joint (rad/s; issue 13: "smooth moves up to 0.5
#: rad/s") and the pauses between moves (s).
OPERATOR_SPEED = 0.5
OPERATOR_PAUSE_S = (0.3, 3.0)
ALL_JOINTS_S = 20.0


def code_5_7(t):
    """Thesis Code 5.7 at time t (s): all joints together. The original advanced its
    counters by 0.01 and 0.02 every 0.01 s, i.e. 1 and 2 rad/s; wrist rotate stays 0."""
    sine, cosine = math.sin(t), math.cos(2.0 * t)
    return [sine * math.pi * 0.75,
            -(0.5 + 0.5 * sine) * 0.5 * math.pi,
            (0.5 + 0.5 * sine) * 0.5 * math.pi,
            (0.5 + 0.5 * cosine) * 0.5 * math.pi,
            0.5 * cosine * math.pi,
            0.0]


def rest_pose(joint):
    """The other joints while `joint` sweeps: 0, the elbow at 90 deg where 6.x says."""
    q = [0.0] * 6
    if joint in ELBOW_AT_90_FOR:
        q[kinematics.ARM_JOINTS.index("elbow_pivot")] = math.pi / 2
    return q


def _sweep_value(phase, lower, upper):
    """One cycle over the range that starts and ends at rest (0, or the end nearest 0):
    0 -> upper -> lower -> 0 when 0 lies inside, else 0 -> far end -> 0."""
    if lower < 0.0 < upper:
        s = math.sin(2.0 * math.pi * phase)
        return upper * s if s >= 0 else -lower * s
    far = lower if abs(lower) > abs(upper) else upper
    near = upper if far == lower else lower
    return near + (far - near) * (0.5 - 0.5 * math.cos(2.0 * math.pi * phase))


def sweep_peak_speed(lower, upper, period):
    """Largest |dq/dt| of one _sweep_value cycle."""
    if lower < 0.0 < upper:
        return max(abs(lower), abs(upper)) * 2.0 * math.pi / period
    return abs(upper - lower) * math.pi / period


def _range(limit):
    """What a joint's motions cover: its limits, or one turn if it has none (a sweep over
    -inf..inf would be NaN). limit: a JointLimit or a Joint."""
    return joints.motion_range(limit.lower, limit.upper)


def single_joint_sweep(joint, t, limits, period=SWEEP_PERIOD_S):
    """Chapter 6.1-6.5: `joint` sweeps its whole range (lower, upper), one cycle per
    `period`, from and back to rest; the others are at rest_pose(joint)."""
    q = rest_pose(joint)
    q[kinematics.ARM_JOINTS.index(joint)] = _sweep_value((t / period) % 1.0, *limits)
    return q


def _blend(q_from, q_to, velocity, limits_order):
    """Duration and function of a cosine blend between two poses within the limits."""
    duration = max([0.0] + [abs(b - a) * math.pi / 2.0 / (SPEED_MARGIN * velocity[n])
                            for a, b, n in zip(q_from, q_to, limits_order)])

    def pose(t):
        w = 0.5 - 0.5 * math.cos(math.pi * min(1.0, t / duration)) if duration else 1.0
        return [a + (b - a) * w for a, b in zip(q_from, q_to)]
    return duration, pose


class Programme(object):
    """Chapter 6 in a loop, within the velocity limits: each joint alone for two cycles
    over its motion range (joints.motion_range: one turn for a joint without position
    limits), then Code 5.7 slowed down for 20 s, with smooth blends between the tests."""

    def __init__(self, limits):
        names = kinematics.ARM_JOINTS
        velocity = {n: limits[n].velocity for n in names}
        segments = []
        for joint in PROGRAMME_SWEEPS:
            lower, upper = _range(limits[joint])
            period = max(SWEEP_PERIOD_S, sweep_peak_speed(lower, upper, 1.0)
                         / (SPEED_MARGIN * velocity[joint]))
            segments.append((CYCLES_PER_SWEEP * period, lambda t, j=joint, p=period, r=(
                lower, upper): single_joint_sweep(j, t, r, p)))
        # Code 5.7's peak speeds are 0.75 pi, pi/4, pi/4, pi/2, pi rad/s at time factor 1.
        peaks = (0.75 * math.pi, 0.25 * math.pi, 0.25 * math.pi, 0.5 * math.pi, math.pi)
        slow = min(SPEED_MARGIN * velocity[n] / p for n, p in zip(names, peaks))
        slow = min(1.0, slow)
        segments.append((ALL_JOINTS_S, lambda t, k=slow: code_5_7(k * t)))
        self.parts = []
        for index, (duration, pose) in enumerate(segments):
            self.parts.append((duration, pose))
            following = segments[(index + 1) % len(segments)][1]
            self.parts.append(_blend(pose(duration), following(0.0), velocity, names))
        self.period = sum(duration for duration, _ in self.parts)

    def __call__(self, t):
        t = t % self.period
        for duration, pose in self.parts:
            if t < duration:
                return pose(t)
            t -= duration
        return self.parts[-1][1](self.parts[-1][0])


class OperatorMotion(object):
    """A healthy arm as an operator moves it (issue 13's trust harness): one or two joints
    at a time, smooth moves (cosine speed profile) of at most OPERATOR_SPEED rad/s (and
    SPEED_MARGIN of each velocity limit), pauses between them, the jaw opening and
    closing now and then, everything inside the limits. Deterministic for a seed.
    Values for every joint of the registry, in its order."""

    def __init__(self, registry, seed=0, start=None):
        self.registry = registry
        self.random = random.Random(seed)
        self.names = list(registry)
        self.pose = list(start) if start is not None else [
            0.5 * sum(j.motion_range) if j.motion_range[0] > 0 or j.motion_range[1] < 0
            else 0.0 for j in registry.values()]
        self.moves = []          # (start time, duration, joint indices, from, to)
        self.planned_until = 0.0

    def _speed(self, joint):
        limit = SPEED_MARGIN * joint.velocity
        return min(limit, OPERATOR_SPEED) if joint.kind == "revolute" else min(limit, 0.05)

    def _plan(self):
        t = self.planned_until + self.random.uniform(*OPERATOR_PAUSE_S)
        count = 1 if self.random.random() < 0.6 else 2
        chosen = self.random.sample(range(len(self.names)), count)
        targets, duration = {}, 0.0
        for index in chosen:
            joint = self.registry[self.names[index]]
            lower, upper = joint.motion_range     # one turn for a joint without limits
            margin = 0.05 * (upper - lower)
            target = self.random.uniform(lower + margin, upper - margin)
            targets[index] = target
            # cosine profile: peak speed = pi/2 * distance / duration
            duration = max(duration, math.pi / 2 * abs(target - self.pose[index])
                           / self._speed(joint))
        duration = max(duration, 0.2)
        self.moves.append((t, duration, {i: (self.pose[i], v) for i, v in targets.items()}))
        for index, target in targets.items():
            self.pose[index] = target
        self.planned_until = t + duration

    def __call__(self, t):
        while self.planned_until <= t:
            self._plan()
        while len(self.moves) > 1 and self.moves[1][0] <= t:
            self.moves.pop(0)
        q = list(self.pose)
        for start, duration, ends in reversed(self.moves):
            for index, (a, b) in ends.items():
                if t < start:
                    q[index] = a
                elif t < start + duration:
                    w = 0.5 - 0.5 * math.cos(math.pi * (t - start) / duration)
                    q[index] = a + (b - a) * w
        return q


SWEEP = "sweep:"


def check_name(name):
    """The name, if motion() knows it: "chapter6", "code_5_7" or "sweep:<joint>" with an
    arm joint; ValueError naming the choices otherwise. Needs no limits, so that commands
    check their arguments before anything runs."""
    if name in ("chapter6", "code_5_7"):
        return name
    if name.startswith(SWEEP) and name[len(SWEEP):] in kinematics.ARM_JOINTS:
        return name
    raise ValueError("unknown motion %r: use chapter6, code_5_7 or sweep:<joint>, <joint> "
                     "one of %s" % (name, ", ".join(kinematics.ARM_JOINTS)))


#: The jaw opens and closes slowly so that it is seen to be live (not in chapter 6).
JAW_PERIOD_S = 8.0


def full_pose(trajectory, registry, t):
    """Every joint of the registry (model.joints), in its order, at t (s): the arm joints
    from trajectory(t) (six values, kinematics.ARM_JOINTS' order), any other joint (the
    jaw) opening and closing over its motion range every JAW_PERIOD_S. Every source sends
    every joint the URDF needs: a joint without tf would be drawn at the fixed frame."""
    arm = dict(zip(kinematics.ARM_JOINTS, trajectory(t)))
    opening = 0.5 - 0.5 * math.cos(2 * math.pi * t / JAW_PERIOD_S)
    return [arm[joint.name] if joint.name in arm
            else joint.motion_range[0] + (joint.motion_range[1] - joint.motion_range[0])
            * opening for joint in registry.values()]


def motion(name, limits):
    """A motion by name (check_name); returns q(t).
    limits: joint name -> raptor_viz.model.joints.JointLimit."""
    check_name(name)
    if name == "chapter6":
        return Programme(limits)
    if name == "code_5_7":
        return code_5_7
    joint = name[len(SWEEP):]
    return lambda t: single_joint_sweep(joint, t, _range(limits[joint]))

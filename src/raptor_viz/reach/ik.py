"""Inverse kinematics of the Raptor: every branch within the joint limits, ranked.

The geometry (docs/kinematics.md, docs/reach.md) makes most of it closed form:

  * tool0 = o4 + d6 z5, and o4 lies d4 to the side of the arm's vertical plane, so the
    azimuth q1 comes from atan2 with two branches: the plane ahead of the target
    ("front") and the plane turned half a turn with the arm reaching back ("back");
  * elevation, elbow and pitch turn about parallel axes: in that plane they are a planar
    3R chain, solved as a 2R triangle (elbow "up"/"down") once the direction of the
    wrist in the plane, phi = theta2 + theta3 + theta4, is known;
  * full pose: the approach direction z5 = z6 gives the wrist yaw (two signs: the wrist
    "flip") and phi, the tool's x axis gives wrist rotate.

Position only leaves two wrist values free (q6 moves nothing, and yaw and phi trade off).
They are chosen near the current pose: the current pose's own (yaw, phi) is tried first,
then a grid of WRIST_YAW_SAMPLES x WRIST_PHI_SAMPLES over yaw's limits and a full turn of
phi; of each branch the candidate nearest the current pose (weighted joint distance) is
kept, so the answer is at most half a grid step (10 deg of yaw, 5 of phi) from the
nearest exact one. q6
keeps its current value.

Each closed-form answer is refined by damped least squares (DLS) within the limits to
REFINE_TOLERANCE. When no candidate lies within the limits, DLS from the candidates
clamped to the limits finds the nearest pose that the limits allow: if it meets the
target the target is reached (at a limit), else the result says how far away tool0
stays (the distance from the target to the reachable envelope) and which joints are at
their limits there. Pure: numpy and raptor_viz.model only (a ClearanceEngine may be
passed in, it is only called).

Targets are checked first (check_position, check_pose): a coordinate or orientation that
is not finite, a matrix that is no rotation, or a position beyond any reach (farther than
FARTHEST_TARGET_ARM_LENGTHS arm lengths) raises TargetRefused, a ValueError naming what
is wrong. Such a target once went on into the arithmetic (nan, or squares that overflow
from about 1e154 m) and came back as a TypeError from deep inside; an answer is also
checked to be finite before it is returned: no NaN ever comes out of the solver.
"""
import collections
import math

import numpy as np

from raptor_viz.model import joints, kinematics
from raptor_viz.reach import workspace

#: Grid of the free wrist values in position-only IK (11 x 36: 20 deg of yaw over its
#: 200 deg, 10 deg of phi): 10,000 random reachable targets need no DLS fallback.
WRIST_YAW_SAMPLES = 11
WRIST_PHI_SAMPLES = 36
#: Error norm (m for position, m and rad for a pose) at which a solution is accepted.
REFINE_TOLERANCE = 1e-10
#: DLS damping (m) and its iteration budget.
DLS_DAMPING = 1e-3
DLS_ITERATIONS = 200
#: The largest joint step (rad) of one DLS iteration.
DLS_MAX_STEP = 0.2
#: How many limit-clamped candidates of each branch the DLS fallback starts from (the
#: least outside the limits).
FALLBACK_SEEDS = 3

#: A joint this close to a limit (rad, 0.006 deg) counts as "at" it in an unreachable
#: result.
AT_LIMIT = 1e-4

#: The farthest target (from base_link) the solver takes, in lengths of the arm: its D-H
#: links laid end to end (Solver.full_length_m, from config/raptor/kinematics.yaml
#: through the D-H table: about 1.9 m, so 1.9 km). Every target beyond it is out
#: of reach and answered "out of reach by X m", which stays a useful answer for a click
#: on anything in the scene; a thousand arm lengths away it is no target anybody meant
#: (a mistyped exponent, a drag gone to infinity) and is refused instead. The answer is
#: sound well beyond this (1e10 m), so the bound is about meaning, not arithmetic.
FARTHEST_TARGET_ARM_LENGTHS = 1000.0
#: How far (max |R^T R - I|) a target's rotation may be from orthonormal: rpy and
#: normalised quaternions give 1e-15; a scale, a shear or a zero matrix is no orientation.
ROTATION_TOLERANCE = 1e-6

Solution = collections.namedtuple("Solution", "q branch distance clearance")
Solution.__doc__ = """q: the six joint angles (rad, ARM_JOINTS order); branch: e.g.
"front/elbow-up/wrist-a"; distance: weighted joint distance from the current pose;
clearance: the ClearanceEngine's result, or None when no engine was given."""

Unreachable = collections.namedtuple("Unreachable", "distance blocking closest_q reason")
Unreachable.__doc__ = """distance: metres from the target to the nearest tool0 position
the limits allow (for a full pose: that of the position, 0 when only the orientation is
out of reach); blocking: joints at a limit in that nearest pose; closest_q: it;
reason: "out of reach" (the links are too short, whatever the limits) or "joint limits"
(the links would reach it, the limits do not let them)."""

Result = collections.namedtuple("Result", "solutions unreachable position",
                                defaults=(None,))
Result.__doc__ = """solutions: [Solution], nearest the current pose first; unreachable: an
Unreachable when there is none, else None; position: of a full pose's Result, the Result
of its position alone (which solve_pose works out on the way), else None."""


#: No joint of the arm reads more than this (rad, about 160,000 turns): a value beyond it
#: is a garbled or fuzzed reading, and a distance to it (squared) would overflow to inf.
MAX_READING_RAD = 1e6


class TargetRefused(ValueError):
    """A target the solver does not take: not finite, no rotation, or beyond any reach.
    Its text is one line naming what is wrong, e.g. "target x is not finite: nan"."""


class Superseded(Exception):
    """A solve given up because its `cancelled()` said so: a newer target came while an
    unreachable one was searched for (seconds), and only the newest is wanted."""


def go_on(cancelled):
    """Raises Superseded when cancelled (a callable, or None: never) says so."""
    if cancelled is not None and cancelled():
        raise Superseded()


def wrap(angle):
    return (np.asarray(angle) + math.pi) % (2.0 * math.pi) - math.pi


def refuse_non_finite(what, names, values):
    """TargetRefused naming the first of values (by its name) that is not finite."""
    for name, value in zip(names, values):
        if not math.isfinite(value):
            raise TargetRefused("%s %s is not finite: %r" % (what, name, float(value)))


class Solver(object):
    """IK of one arm: its D-H table and limits (default: the package's files).

    weights: per joint, for the distance from the current pose (default all 1: a radian
    of any joint counts the same). clearance: an object with evaluate({joint: value}),
    such as raptor_viz.clearance.engine.ClearanceEngine, or None; extra_positions: the
    other joints' values it needs (the jaw opening).
    """

    def __init__(self, table=None, registry=None, weights=None, clearance=None,
                 extra_positions=None):
        self.table = kinematics.load_dh_table() if table is None else table
        registry = joints.load() if registry is None else registry
        self.names = kinematics.ARM_JOINTS
        self.lower = np.array([registry[n].lower for n in self.names])
        self.upper = np.array([registry[n].upper for n in self.names])
        self.weights = np.ones(6) if weights is None else np.asarray(weights, dtype=float)
        self.clearance = clearance
        self.extra_positions = dict(extra_positions or {})
        t = self.table
        self.a1, self.a2, self.a3, self.a4 = t.a[0], t.a[1], t.a[2], t.a[3]
        self.d1, self.d4, self.d6 = t.d[0], t.d[3], t.d[5]
        self.offset = np.asarray(t.theta_offset)
        # Each D-H frame moves d along z and a along x: no joint values put tool0
        # farther from base_link than all of them end to end.
        self.full_length_m = float(np.sum(np.abs(t.a)) + np.sum(np.abs(t.d)))
        self.farthest_target_m = FARTHEST_TARGET_ARM_LENGTHS * self.full_length_m
        self._section = None      # the workspace section, made when first needed

    # -- what it takes ------------------------------------------------------------------
    def check_position(self, target):
        """The target (m, base_link) as a float (3,) array; TargetRefused when a
        coordinate is not finite or it lies farther than farthest_target_m."""
        target = np.array(target, dtype=float).reshape(-1)
        if target.shape != (3,):
            raise TargetRefused("target must be x, y, z, not %d numbers" % target.size)
        refuse_non_finite("target", "xyz", target)
        for axis, value in zip("xyz", target):     # named, and no square overflows below
            if abs(value) > self.farthest_target_m:
                raise TargetRefused("target %s = %.4g m: %s" % (axis, value, self._beyond()))
        distance = math.hypot(*target)
        if distance > self.farthest_target_m:
            raise TargetRefused("target %.4g m from base_link: %s" % (distance, self._beyond()))
        return target

    def _beyond(self):
        return ("beyond any reach (the solver takes targets up to %.0f m from base_link, "
                "%g times the arm's %.3f m)" % (self.farthest_target_m,
                                                 FARTHEST_TARGET_ARM_LENGTHS,
                                                 self.full_length_m))

    def check_pose(self, pose):
        """The target pose as a float 4x4 array; TargetRefused when its position is
        refused (check_position), or its rotation is not finite or no rotation."""
        pose = np.array(pose, dtype=float)
        if pose.shape != (4, 4):
            raise TargetRefused("target pose must be a 4x4 matrix, not %s" % (pose.shape,))
        self.check_position(pose[:3, 3])
        rotation = pose[:3, :3]
        refuse_non_finite("target orientation", ["r%d%d" % (i, j) for i in range(3)
                                                 for j in range(3)], rotation.reshape(-1))
        skew = float(np.max(np.abs(rotation.T @ rotation - np.eye(3))))
        if skew > ROTATION_TOLERANCE or np.linalg.det(rotation) < 0.0:
            raise TargetRefused("target orientation is no rotation (|R^T R - I| = %.3g, "
                                "det %.3g)" % (skew, np.linalg.det(rotation)))
        return pose

    def check_current(self, current):
        """The pose distances are measured from: default_current() for None; ValueError
        when a joint's value is not finite (every distance would be nan)."""
        if current is None:
            return self.default_current()
        current = np.array(current, dtype=float).reshape(-1)
        if current.shape != (6,):
            raise ValueError("current pose must have 6 joint values, not %d" % current.size)
        for name, value in zip(self.names, current):
            if not math.isfinite(value):
                raise ValueError("current pose %s is not finite: %r" % (name, float(value)))
            if abs(value) > MAX_READING_RAD:
                raise ValueError("current pose %s is beyond any reading: %r rad (more than "
                                 "%g)" % (name, float(value), MAX_READING_RAD))
        return current

    def checked_result(self, result, target):
        """result, after making sure it has no value that is not finite: FloatingPointError
        (a bug to report, not a target to refuse) rather than a NaN handed on."""
        values = [v for s in result.solutions for v in list(s.q) + [s.distance]]
        if result.unreachable is not None:
            values += [result.unreachable.distance] + list(result.unreachable.closest_q)
        if not np.all(np.isfinite(values)):
            raise FloatingPointError("IK of target %s gave a value that is not finite"
                                     % np.asarray(target).tolist())
        return result

    # -- helpers ----------------------------------------------------------------------
    def default_current(self):
        """The pose distances are measured from when none is given: the middle of each
        joint's range (0 for a joint without limits)."""
        mid = (np.where(np.isfinite(self.lower), self.lower, 0.0)
               + np.where(np.isfinite(self.upper), self.upper, 0.0)) / 2.0
        return mid

    def into_limits(self, q):
        """q (N, 6) with each angle moved by whole turns into its limits where it can be;
        returns (q, within (N,) bool). q is not clipped: its violation still ranks it."""
        q = np.array(q, dtype=float)
        for shift in (0.0, 2.0 * math.pi, -2.0 * math.pi):
            moved = q + shift
            fits = (moved >= self.lower - 1e-12) & (moved <= self.upper + 1e-12)
            outside = (q < self.lower - 1e-12) | (q > self.upper + 1e-12)
            q = np.where(outside & fits, moved, q)
        within = np.all((q >= self.lower - 1e-12) & (q <= self.upper + 1e-12), axis=-1)
        return q, within

    def violation(self, q):
        return np.maximum(self.lower - q, 0.0) + np.maximum(q - self.upper, 0.0)

    def distance(self, q, current):
        return np.sqrt(np.sum(self.weights * (q - current) ** 2, axis=-1))

    def _azimuth(self, x, y, lateral):
        """q1 and the in-plane forward distance for both branches: (2, ...) arrays."""
        rho2 = x * x + y * y - lateral * lateral
        ok = rho2 >= 0.0
        forward = np.sqrt(np.where(ok, rho2, 0.0))
        out_q, out_r = [], []
        for sign in (1.0, -1.0):
            r = sign * forward
            out_q.append(math.atan2(y, x) - np.arctan2(-lateral, r))
            out_r.append(r)
        return np.array(out_q), np.array(out_r), ok

    def _two_link(self, px, py):
        """theta2, theta3 of the 2R triangle to (px, py) for elbow sign +1/-1: (2, ...)."""
        c3 = (px * px + py * py - self.a2 ** 2 - self.a3 ** 2) / (2.0 * self.a2 * self.a3)
        ok = np.abs(c3) <= 1.0 + 1e-12
        c3 = np.clip(c3, -1.0, 1.0)
        th2, th3 = [], []
        for sign in (1.0, -1.0):
            t3 = sign * np.arccos(c3)
            th2.append(np.arctan2(py, px) - np.arctan2(self.a3 * np.sin(t3),
                                                       self.a2 + self.a3 * np.cos(t3)))
            th3.append(t3)
        return np.array(th2), np.array(th3), ok

    # -- position only -----------------------------------------------------------------
    def position_candidates(self, target, current):
        """Closed-form candidates (M, 6), their branch names and geometric validity."""
        x, y, z = (float(v) for v in target)
        yaw = np.linspace(self.lower[4], self.upper[4], WRIST_YAW_SAMPLES) \
            if np.isfinite(self.lower[4]) else np.linspace(-math.pi, math.pi,
                                                           WRIST_YAW_SAMPLES)
        phi = np.linspace(-math.pi, math.pi, WRIST_PHI_SAMPLES, endpoint=False)
        theta_cur = current + self.offset
        q5 = np.concatenate([[current[4]], np.repeat(yaw, phi.size)])
        ph = np.concatenate([[theta_cur[1] + theta_cur[2] + theta_cur[3]],
                             np.tile(phi, yaw.size)])
        th5 = q5 + self.offset[4]
        lateral = self.d4 + self.d6 * np.cos(th5)
        reach = self.a4 - self.d6 * np.sin(th5)   # along x4 in the plane
        q1, forward, ok1 = self._azimuth(x, y, lateral)          # (2, M)
        wx = forward - self.a1 - reach * np.cos(ph)
        wz = z - self.d1 - reach * np.sin(ph)
        qs, names, valid = [], [], []
        for ai, az in enumerate(("front", "back")):
            th2, th3, ok2 = self._two_link(wx[ai], wz)
            for ei, elbow in enumerate(("elbow-a", "elbow-b")):
                th4 = ph - th2[ei] - th3[ei]
                theta = np.stack([q1[ai], th2[ei], th3[ei], th4, th5,
                                  np.full_like(th5, theta_cur[5])], axis=-1)
                qs.append(wrap(theta - self.offset))
                names += ["%s/%s" % (az, elbow)] * th5.size
                valid.append(ok1 & ok2)
        q = np.concatenate(qs)
        q[:, 5] = current[5]     # q6 does not move tool0: it stays where it is
        return q, np.array(names), np.concatenate(valid)

    def solve_position(self, target, current=None, cancelled=None):
        """Result of a position (3,) of tool0 in base_link (m), ranked from current (six
        joint values, default_current() for None). TargetRefused: see check_position.
        cancelled: None, or a callable asked at each search step; when it returns True
        the solve raises Superseded."""
        target = self.check_position(target)
        current = self.check_current(current)
        return self.checked_result(self._solve_position(target, current, cancelled), target)

    def _solve_position(self, target, current, cancelled=None):
        q, names, valid = self.position_candidates(target, current)
        q, within = self.into_limits(q)
        good = valid & within
        solutions = self._best_per_branch(
            q[good], names[good], current,
            lambda qq: self._refine(qq, target, None, cancelled=cancelled))
        if solutions:
            return Result(solutions, None)
        use = valid if valid.any() else np.ones(len(q), dtype=bool)
        return self._fallback(q[use], names[use], target, current,
                              geometric=bool(valid.any()), cancelled=cancelled)

    # -- full pose ---------------------------------------------------------------------
    def pose_candidates(self, pose):
        pose = np.asarray(pose, dtype=float)
        p, rot = pose[:3, 3], pose[:3, :3]
        approach = rot[:, 2]
        w = p - self.d6 * approach      # o4
        q1, forward, ok1 = self._azimuth(w[0], w[1], np.array(self.d4))
        qs, names, valid = [], [], []
        for ai, az in enumerate(("front", "back")):
            c1, s1 = math.cos(q1[ai]), math.sin(q1[ai])
            side = np.array([s1, -c1, 0.0])          # z1 = z3
            c5 = float(approach @ side)
            u = float(approach @ np.array([c1, s1, 0.0]))
            v = float(approach[2])
            in_plane = math.hypot(u, v)
            for wi, (wname, sign) in enumerate((("wrist-a", 1.0), ("wrist-b", -1.0))):
                s5 = sign * in_plane
                th5 = math.atan2(s5, c5)
                if in_plane > 1e-12:
                    ph = math.atan2(-v / s5, -u / s5)
                else:   # approach across the plane: phi is free, keep the wrist straight
                    ph = math.atan2(float(w[2] - self.d1), float(forward[ai] - self.a1))
                wx = forward[ai] - self.a1 - self.a4 * math.cos(ph)
                wz = w[2] - self.d1 - self.a4 * math.sin(ph)
                th2, th3, ok2 = self._two_link(np.array(wx), np.array(wz))
                for ei, elbow in enumerate(("elbow-a", "elbow-b")):
                    th4 = ph - th2[ei] - th3[ei]
                    theta = np.array([q1[ai], th2[ei], th3[ei], th4, th5, 0.0])
                    q = wrap(theta - self.offset)
                    frame5 = kinematics.forward_frames(q, self.table)[5]
                    r56 = frame5[:3, :3].T @ rot
                    q[5] = wrap(math.atan2(r56[1, 0], r56[0, 0]) - self.offset[5])
                    qs.append(q)
                    names.append("%s/%s/%s" % (az, elbow, wname))
                    valid.append(bool(ok1) and bool(ok2))
        return np.array(qs), np.array(names), np.array(valid)

    def solve_pose(self, pose, current=None, cancelled=None):
        """Result of a pose (4x4) of tool0 in base_link, ranked from current (as
        solve_position; cancelled too). TargetRefused: see check_pose. Without a
        solution, the Result's position is that of the position alone."""
        pose = self.check_pose(pose)
        current = self.check_current(current)
        result = self._solve_pose(pose, current, cancelled)
        if result.position is not None:
            self.checked_result(result.position, pose[:3, 3])
        return self.checked_result(result, pose)

    def _solve_pose(self, pose, current, cancelled=None):
        q, names, valid = self.pose_candidates(pose)
        q, within = self.into_limits(q)
        good = valid & within
        solutions = self._best_per_branch(
            q[good], names[good], current,
            lambda qq: self._refine(qq, pose[:3, 3], pose, cancelled=cancelled))
        if solutions:
            return Result(solutions, None)
        # Say whether the position alone is reachable: then only the orientation is not.
        position = self._solve_position(pose[:3, 3], current, cancelled)
        if position.unreachable is not None:
            return position._replace(position=position)
        seeds = q[valid] if valid.any() else q
        refined = [self._refine(s, pose[:3, 3], pose, cancelled=cancelled) for s in seeds]
        ok = [r for r in refined if r is not None]
        if ok:
            return Result(self._rank([(r, "limit-refined") for r in ok], current), None)
        best = seeds[np.argmin(np.sum(self.violation(self.into_limits(seeds)[0]), axis=1))] \
            if len(seeds) else current
        clamped = np.clip(best, self.lower, self.upper)
        return Result([], Unreachable(0.0, self._blocking(clamped), clamped, "joint limits"),
                      position)

    # -- shared --------------------------------------------------------------------------
    def _best_per_branch(self, q, names, current, refine):
        chosen = []
        if len(q):
            dist = self.distance(q, current)
            for name in sorted(set(names)):
                index = np.flatnonzero(names == name)
                for i in index[np.argsort(dist[index])][:3]:   # next best if one fails
                    refined = refine(q[i])
                    if refined is not None:
                        chosen.append((refined, name))
                        break
        return self._rank(chosen, current)

    def _rank(self, chosen, current):
        out = []
        for q, name in chosen:
            if any(np.allclose(q, other.q, atol=1e-7) for other in out):
                continue      # two branches that meet (a singular target)
            out.append(Solution(q, name, float(self.distance(q, current)),
                                self._clearance(q)))
        return sorted(out, key=lambda s: s.distance)

    def _clearance(self, q):
        if self.clearance is None:
            return None
        positions = dict(self.extra_positions)
        positions.update(zip(self.names, (float(v) for v in q)))
        return self.clearance.evaluate(positions)

    def _error(self, q, target, pose):
        frame = kinematics.forward(q, self.table)
        e = target - frame[:3, 3]
        if pose is None:
            return e, frame
        r = pose[:3, :3] @ frame[:3, :3].T     # the rotation still to make, in base axes
        angle_axis = 0.5 * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
        return np.concatenate([e, angle_axis]), frame

    def jacobian(self, q):
        """The geometric Jacobian (6, 6) of tool0: linear rows, then angular."""
        frames = kinematics.forward_frames(q, self.table)
        p = frames[6][:3, 3]
        z = frames[:6, :3, 2]
        o = frames[:6, :3, 3]
        return np.vstack([np.cross(z, p - o).T, z.T])

    def _dls_step(self, q, e, rows):
        """One DLS step that keeps the limits: a joint the step would push through its
        limit is held there and the step is solved again with the others (an active set),
        so that convergence stays quadratic when the answer lies on a limit."""
        jac = self.jacobian(q)[:rows]
        free = np.ones(6, dtype=bool)
        for _ in range(6):
            j = jac[:, free]
            step = np.zeros(6)
            step[free] = j.T @ np.linalg.solve(j @ j.T + DLS_DAMPING ** 2 * np.eye(rows), e)
            out = free & (((q + step) < self.lower) | ((q + step) > self.upper))
            if not out.any():
                break
            free &= ~out
        largest = np.max(np.abs(step))
        if largest > DLS_MAX_STEP:     # far from the target: DLS steps would overshoot
            step *= DLS_MAX_STEP / largest
        return np.clip(q + step, self.lower, self.upper)

    def _refine(self, q, target, pose, iterations=DLS_ITERATIONS, cancelled=None):
        """DLS within the limits; the refined q, or None when it does not converge."""
        q = np.clip(np.array(q, dtype=float), self.lower, self.upper)
        rows = 3 if pose is None else 6
        for _ in range(iterations):
            go_on(cancelled)
            e, _ = self._error(q, target, pose)
            if np.linalg.norm(e) < REFINE_TOLERANCE:
                return q
            q = self._dls_step(q, e, rows)
        return None

    def nearest_allowed(self, seed, target, iterations=3 * DLS_ITERATIONS, cancelled=None):
        """DLS within the limits towards the target: the q whose tool0 came nearest it
        (the best seen: away from the target DLS need not descend at every step)."""
        q = np.clip(np.array(seed, dtype=float), self.lower, self.upper)
        best_q, best_d = q, float(np.linalg.norm(self._error(q, target, None)[0]))
        for _ in range(iterations):
            go_on(cancelled)
            e, _ = self._error(q, target, None)
            d = float(np.linalg.norm(e))
            if d < best_d:
                best_q, best_d = q, d
            if d < REFINE_TOLERANCE:
                break
            q_new = self._dls_step(q, e, 3)
            if np.max(np.abs(q_new - q)) < 1e-13:
                break
            q = q_new
        return best_q, best_d

    def _blocking(self, q):
        return [n for n, v, lo, hi in zip(self.names, q, self.lower, self.upper)
                if v <= lo + AT_LIMIT or v >= hi - AT_LIMIT]

    def section(self):
        """The workspace section of this solver's table and limits (made once)."""
        if self._section is None:
            self._section = workspace.Section(self.table)
            self._section.bounds = list(zip(self.lower[1:5], self.upper[1:5]))
            self._section.azimuth_range = (self.lower[0], self.upper[0])
        return self._section

    def _fallback(self, seeds, names, target, current, geometric, cancelled=None):
        """No closed-form candidate within the limits: DLS from the least-violating ones
        (a target reached with a joint on its limit); else the nearest point of the
        envelope (workspace.nearest_point), the global one, not DLS's local one."""
        violation = np.sum(self.violation(seeds), axis=1)
        order = []
        for name in sorted(set(names)):
            index = np.flatnonzero(names == name)
            order += list(index[np.argsort(violation[index])][:FALLBACK_SEEDS])
        order.sort(key=lambda i: violation[i])
        best_q, best_d = None, float("inf")
        # Out of reach whatever the limits (no closed-form candidate at all): no DLS run
        # from the seeds can get there, and they cost seconds in all (a dragged target
        # lagging behind); the envelope's nearest point, polished, is the answer
        # (test_behind_the_azimuth_s_range_... and ..._nearest_of_the_envelope check it).
        for seed in (seeds[order] if geometric else []):
            q, d = self.nearest_allowed(seed, target, cancelled=cancelled)
            if d < best_d:
                best_q, best_d = q, d
            if best_d < REFINE_TOLERANCE:
                break
        if best_d < REFINE_TOLERANCE:
            return Result(self._rank([(best_q, "at-limit")], current), None)
        go_on(cancelled)
        envelope_q = workspace.nearest_point(self.section(), target)[1]
        # polished by DLS: the section's search keeps the azimuth inside its limits, DLS
        # puts it on the limit when the nearest point lies there
        envelope_q, envelope_d = self.nearest_allowed(envelope_q, target,
                                                      cancelled=cancelled)
        if envelope_d < best_d:
            best_q, best_d = envelope_q, envelope_d
        if best_d < REFINE_TOLERANCE:     # the envelope's search found it after all
            return Result(self._rank([(best_q, "at-limit")], current), None)
        if best_q is None:    # every distance nan: what the checks on the target prevent
            raise FloatingPointError("IK of target %s: no finite distance to the envelope"
                                     % np.asarray(target).tolist())
        return Result([], Unreachable(best_d, self._blocking(best_q), best_q,
                                      "joint limits" if geometric else "out of reach"))

"""The preview of a target: can the arm get there from the measured pose, and how?

From a target (a tool0 position, or a full pose) and the measured joint values it gives
(docs/reach.md, "The preview"):

  * the verdict: reachable; reachable only in collision (with the pair); out of reach
    by X m (the links are too short); blocked by a limit (which joints); and for a full
    pose whose orientation cannot be reached, the position-only answer, said so;
  * the best solution (raptor_viz.reach.ik, ranked from the measured pose; of those, the
    nearest one that is not in contact);
  * per-joint deltas, solution - measured: what to move on the master arm. A joint that
    turns without limits (the continuous wrist) is taken modulo a turn, the short way;
  * per-joint flags and per-link levels for the view: at or near a limit amber, blocked
    red; the links of a pair closer than its warning distance amber, in contact red.

A target the solver refuses (not finite, no rotation, beyond any reach: ik.TargetRefused)
has no Preview: refused_text is what the view says instead, at REFUSED_LEVEL, and
failed_text for a solve that raised something else (a bug), so that neither leaves the
last verdict standing for it.

The levels and colours are the severity table's (raptor_viz.link.severity): amber means
"look before acting", red "this will not work as shown", as for health and clearance.
The clearance is checked when its engine can be built (coal installed); otherwise every
verdict says "clearance not checked" rather than "reachable" alone.

Pure: numpy and the raptor_viz layers below; the node (nodes/preview.py) does the ROS.
"""
import collections
import math

import numpy as np

from raptor_viz.link import severity
from raptor_viz.model import kinematics, transforms
from raptor_viz.reach import ik

#: Verdict codes (msg/Preview.msg's constants, the same numbers).
REACHABLE = 0
IN_COLLISION = 1
OUT_OF_REACH = 2
BLOCKED_BY_LIMIT = 3
#: The newest target has no verdict (refused_text, failed_text): raptor/preview says so,
#: so that no view keeps showing the verdict of an older target.
NO_ANSWER = 4
VERDICT_NAMES = {REACHABLE: "reachable", IN_COLLISION: "reachable only in collision",
                 OUT_OF_REACH: "out of reach", BLOCKED_BY_LIMIT: "blocked by a limit"}

#: A joint closer than this to a limit (rad, 5 deg) is flagged "near limit": a few degrees
#: is what an operator on the master arm cannot hold steady (the emulator's master-arm
#: noise and the arm's 0.5 deg sensor tolerance, health.yaml, are well inside it), so a
#: solution this close to a stop may end on it.
NEAR_LIMIT_RAD = math.radians(5.0)

FLAG_NONE = ""
FLAG_NEAR_LIMIT = "near limit"
FLAG_AT_LIMIT = "at limit"
FLAG_BLOCKED = "blocked"
#: Each flag's level: the severity table's numbers and colours (link/severity.py).
FLAG_LEVELS = collections.OrderedDict([
    (FLAG_NONE, severity.OK),
    (FLAG_NEAR_LIMIT, severity.WARN),
    (FLAG_AT_LIMIT, severity.WARN),
    (FLAG_BLOCKED, severity.ERROR),
])

NOT_CHECKED = "clearance not checked"

#: The text of a target that has no verdict: refused by the solver, or its solve failed.
REFUSED = "refused"
FAILED = "failed"
#: Their level: like a target out of reach, this will not work as shown.
REFUSED_LEVEL = severity.ERROR
#: A dragged target's quaternion shorter than this is no orientation (rviz sends unit
#: ones, to float precision).
SHORTEST_QUATERNION = 1e-6

Preview = collections.namedtuple(
    "Preview", "verdict text out_of_reach_m has_solution position_only solution branch "
               "measured delta joint_flags joint_levels link_levels collision_pair "
               "clearance_level clearance_distance clearance_checked")
Preview.__doc__ = """verdict: a code above; text: one line for the operator (without the
"PREVIEW" the view puts before it); out_of_reach_m: m from the target to the nearest
point the arm can reach (0 when reached); has_solution: a solution exists (the preview
arm moves and is drawn); position_only: a full pose was asked and only its position is
reached (or only a position was asked); solution: the six joint values (rad, ARM_JOINTS order) of
the best solution, or of the nearest pose the limits allow when there is none; branch:
its IK branch, "" without one; measured: the measured six; delta: solution - measured
(continuous joints the short way); joint_flags, joint_levels: per joint, FLAG_* and its
level; link_levels: {link: level} of the links to colour (joint flags colour the link
the joint moves, the clearance pair its links); collision_pair: (a, b) of the closest
pair when it is closer than its warning distance, else None; clearance_level,
clearance_distance: the clearance of the solution (OK and inf when not checked);
clearance_checked: whether it was."""


def deltas(solution, measured, continuous):
    """solution - measured per joint; continuous: per joint, True when it turns without
    limits: its delta is wrapped into -pi..pi (the short way round)."""
    delta = np.asarray(solution, dtype=float) - np.asarray(measured, dtype=float)
    return np.where(continuous, ik.wrap(delta), delta)


def limit_flags(q, lower, upper, blocking=(), names=kinematics.ARM_JOINTS,
                near=NEAR_LIMIT_RAD):
    """FLAG_* per joint of q: blocked (named in blocking), at limit (within ik.AT_LIMIT),
    near limit (within `near`), else none. A joint without limits is never flagged."""
    flags = []
    for name, value, lo, hi in zip(names, q, lower, upper):
        margin = min(value - lo, hi - value)
        if name in blocking:
            flags.append(FLAG_BLOCKED)
        elif not math.isfinite(margin):
            flags.append(FLAG_NONE)
        elif margin <= ik.AT_LIMIT:
            flags.append(FLAG_AT_LIMIT)
        elif margin < near:
            flags.append(FLAG_NEAR_LIMIT)
        else:
            flags.append(FLAG_NONE)
    return flags


def link_levels(joint_levels, child_links, clearance=None, names=kinematics.ARM_JOINTS):
    """{link: level > OK}: each flagged joint's child link (child_links: joint -> link),
    and the two bodies of a clearance pair above OK that are links (not vehicle parts or
    the seabed: those are not part of the preview arm). The most severe wins."""
    levels = {}
    for name, level in zip(names, joint_levels):
        link = child_links.get(name)
        if level > severity.OK and link is not None:
            levels[link] = max(level, levels.get(link, severity.OK))
    if clearance is not None and clearance.pair is not None and clearance.level > severity.OK:
        moving = set(child_links.values())
        for body in clearance.pair:
            if body in moving:
                levels[body] = max(clearance.level, levels.get(body, severity.OK))
    return levels


def format_m(value):
    return "%.3f m" % value


def target_pose(position, quaternion):
    """The 4x4 of a dragged target from its position (m) and quaternion (x, y, z, w), as
    the marker's feedback carries them; the quaternion is normalised. ik.TargetRefused
    (a ValueError) when a value is not finite or the quaternion is near zero."""
    ik.refuse_non_finite("target", "xyz", position)
    ik.refuse_non_finite("target orientation", "xyzw", quaternion)
    q = np.array(quaternion, dtype=float)
    norm = math.hypot(*q)      # no overflow to inf for a huge but finite quaternion
    if norm < SHORTEST_QUATERNION:
        raise ik.TargetRefused("target orientation %s is no rotation" % q.tolist())
    return transforms.homogeneous(position, q / norm)


def refused_text(error):
    """The line for a target the solver refused (the error names what is wrong)."""
    return "%s: %s" % (REFUSED, error)


def failed_text(error):
    """The line for a target whose solve raised: the error is a bug; the log has more."""
    return "%s: %s: %s (see raptor_preview's log)" % (FAILED, type(error).__name__, error)


class Previewer(object):
    """The preview of targets for one arm.

    solver: an ik.Solver (its clearance engine, if any, is called for every solution);
    child_links: joint -> the link it moves (display.health_markers.joint_child_links);
    clearance_reason: why the clearance is not checked when solver.clearance is None
    (e.g. "coal is not installed"), said in every verdict."""

    def __init__(self, solver, child_links, clearance_reason="no clearance engine"):
        self.solver = solver
        self.child_links = dict(child_links)
        self.clearance_reason = clearance_reason
        self.continuous = ~(np.isfinite(solver.lower) & np.isfinite(solver.upper))

    def preview(self, measured, position=None, pose=None, jaw=None, cancelled=None):
        """The Preview of a target: position (3,) in base_link (m), or pose (4x4); from
        the measured six joint values (rad, ARM_JOINTS order). jaw: the measured jaw
        opening (m), for the clearance of the jaws, or None (then the jaws are checked
        closed, and the verdict says so). cancelled: as the solver's (ik.Superseded)."""
        measured = np.asarray(measured, dtype=float)
        if (position is None) == (pose is None):
            raise ValueError("give a position or a pose, not %s" % (
                "both" if position is not None else "neither"))
        notes = []
        if self.solver.clearance is not None:
            jaw_value = jaw
            if jaw_value is None or not math.isfinite(jaw_value):
                jaw_value = 0.0
                notes.append("jaws checked closed (no jaw value measured)")
            self.solver.extra_positions = {"jaw": float(jaw_value)}
        position_only = pose is None
        if pose is not None:
            result = self.solver.solve_pose(pose, measured, cancelled)
            # the position alone, as solve_pose worked it out: solved again it cost the
            # seconds of an out-of-reach search twice
            if not result.solutions and result.position.solutions:
                result, position_only = result.position, True
                notes.append("orientation not reachable: position only")
        else:
            result = self.solver.solve_position(position, measured, cancelled)
        if result.solutions:
            return self._reached(result, measured, position_only, notes)
        return self._not_reached(result.unreachable, measured, position_only, notes)

    def _checked_notes(self, notes):
        if self.solver.clearance is None:
            return notes + ["%s (%s)" % (NOT_CHECKED, self.clearance_reason)]
        return notes

    def _reached(self, result, measured, position_only, notes):
        free = [s for s in result.solutions
                if s.clearance is None or s.clearance.level < severity.ERROR]
        best = free[0] if free else result.solutions[0]
        clearance = best.clearance
        flags = limit_flags(best.q, self.solver.lower, self.solver.upper)
        levels = [FLAG_LEVELS[f] for f in flags]
        pair = None
        if clearance is not None and clearance.pair is not None \
                and clearance.level > severity.OK:
            pair = tuple(clearance.pair)
        if free:
            verdict, text = REACHABLE, VERDICT_NAMES[REACHABLE]
        else:
            verdict = IN_COLLISION
            text = "%s: %s - %s" % (VERDICT_NAMES[IN_COLLISION], pair[0], pair[1])
        at = [n for n, f in zip(self.solver.names, flags) if f != FLAG_NONE]
        if at:
            text += "; %s" % ", ".join("%s %s" % (n, f) for n, f in
                                       zip(self.solver.names, flags) if f != FLAG_NONE)
        if free and pair is not None:
            text += "; close: %s - %s %.0f mm" % (pair[0], pair[1], clearance.distance * 1e3)
        notes = self._checked_notes(notes)
        if notes:
            text += "; " + "; ".join(notes)
        return Preview(
            verdict=verdict, text=text, out_of_reach_m=0.0, has_solution=True,
            position_only=position_only, solution=np.array(best.q), branch=best.branch,
            measured=measured, delta=deltas(best.q, measured, self.continuous),
            joint_flags=flags, joint_levels=levels,
            link_levels=link_levels(levels, self.child_links, clearance, self.solver.names),
            collision_pair=pair,
            clearance_level=clearance.level if clearance is not None else severity.OK,
            clearance_distance=clearance.distance if clearance is not None else math.inf,
            clearance_checked=clearance is not None)

    def _not_reached(self, unreachable, measured, position_only, notes):
        q = np.array(unreachable.closest_q, dtype=float)
        flags = limit_flags(q, self.solver.lower, self.solver.upper, unreachable.blocking)
        levels = [FLAG_LEVELS[f] for f in flags]
        if unreachable.reason == "out of reach":
            verdict = OUT_OF_REACH
            text = "out of reach by %s" % format_m(unreachable.distance)
        else:
            verdict = BLOCKED_BY_LIMIT
            text = "blocked by the limit of %s" % (", ".join(unreachable.blocking) or "a joint")
            if unreachable.distance > 0:
                text += " (%s short)" % format_m(unreachable.distance)
        notes = self._checked_notes(notes)
        if notes:
            text += "; " + "; ".join(notes)
        return Preview(
            verdict=verdict, text=text, out_of_reach_m=float(unreachable.distance),
            has_solution=False, position_only=position_only, solution=q, branch="",
            measured=measured, delta=deltas(q, measured, self.continuous),
            joint_flags=flags, joint_levels=levels,
            # without a solution the preview arm is neither moved nor drawn: nothing of
            # it is coloured
            link_levels={}, collision_pair=None, clearance_level=severity.OK,
            clearance_distance=math.inf, clearance_checked=False)


def clearance_engine(urdf, vehicle=""):
    """(engine, None) of the clearance engine for the URDF (the package's thresholds,
    hulls and allowed-collision matrix, and the vehicle as raptor_clearance takes it: a
    name in config/vehicle/, a file path, or "" for none), or (None, reason) when coal,
    which the engine needs, is not installed. A bad data file raises (the node stops
    with one line): only a missing library is tolerated."""
    try:
        from raptor_viz.clearance import builder   # the one builder (imports coal)
    except ImportError as error:     # coal (pip) is the one optional dependency
        return None, "coal is not installed: %s" % error
    return builder.build_engines(urdf, vehicle or "")[0].full, None


def envelope_outline(section, steps=None, cell=0.02, closing_cells=3):
    """The outer boundary of the workspace section (r, z) as one closed polyline (N, 2),
    m: the occupancy image of the samples (workspace.occupancy), gaps closed for drawing
    (workspace.closed), its longest 0.5 contour. For the view only, never a number.
    steps: the grid (default 2 deg of elevation and elbow, 10 of pitch, 20 of yaw: a
    second to compute; the closing fills the 2 deg gaps at the full reach, 6 cm)."""
    from raptor_viz.reach import workspace
    steps = steps or (math.radians(2.0), math.radians(2.0), math.radians(10.0),
                      math.radians(20.0))
    r, z, _ = section.sample(steps)
    grid, (r0, z0) = workspace.occupancy(r, z, cell)
    # empty cells all round, first: the closing's dilation needs room to grow (clipped at
    # the image's edge, the erosion would not take it back), and a contour that touches
    # the edge stops there, open, in pieces
    margin = closing_cells + 1
    grid = workspace.closed(np.pad(grid, margin), closing_cells)
    r0, z0 = r0 - margin * cell, z0 - margin * cell
    rows, cols = grid.shape
    lines = contour_lines(r0 + (np.arange(cols) + 0.5) * cell,
                          z0 + (np.arange(rows) + 0.5) * cell, grid.astype(float), 0.5)
    return max(lines, key=len)


def contour_lines(x, y, values, level, use_contourpy=True):
    """The level's contour lines [(N, 2), ...] of values (rows = y, cols = x): with
    contourpy, matplotlib's contour engine since 3.6 (Debian 12), else with matplotlib's
    own contour (Ubuntu 20.04's matplotlib 3.1 has no contourpy)."""
    if use_contourpy:
        try:
            import contourpy
        except ImportError:
            pass
        else:
            return contourpy.contour_generator(x=x, y=y, z=values).lines(level)
    from matplotlib.figure import Figure      # no window: a figure without a canvas
    return [np.asarray(line) for line in
            Figure().add_subplot(1, 1, 1).contour(x, y, values, levels=[level]).allsegs[0]]


def turned(outline, azimuth):
    """The section's outline (N, 2) of (r, z) placed in base_link (N, 3) in the vertical
    plane at the given azimuth (rad) about z."""
    outline = np.asarray(outline, dtype=float)
    return np.column_stack([outline[:, 0] * math.cos(azimuth),
                            outline[:, 0] * math.sin(azimuth), outline[:, 1]])

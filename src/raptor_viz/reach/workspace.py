"""The workspace of tool0: the vertical section of thesis Figure 4.2 and its key numbers.

Computed from the D-H model and the joint limits, not drawn. The section is the arm's
plane at azimuth 0: elevation, elbow, pitch and yaw are sampled over their limits (wrist
rotate moves tool0 not at all), and each sample's tool0 is placed at (r, z), r its
horizontal distance from the azimuth axis (negative behind it, x < 0) and z its height.
Any other azimuth within the limits turns the same section about the z axis, so the
numbers hold for the whole azimuth range and the 3D envelope is the section swept over it.

Every extreme is found on the grid and then refined around the best sample by a pattern
search (as dev/raptor_viz_dev/reach.py refines the reach).
"""
import collections
import math

import numpy as np

from raptor_viz.model import joints, kinematics

#: Grid of the section (rad): 1 deg of elevation and elbow, 5 deg of pitch, 20 of yaw.
SECTION_STEPS = (math.radians(1.0), math.radians(1.0), math.radians(5.0), math.radians(20.0))
#: The coarser grid the key numbers start from (4 deg, 4, 10, 20): the refinement does the
#: rest, as in dev/raptor_viz_dev/reach.py.
NUMBERS_STEPS = (math.radians(4.0), math.radians(4.0), math.radians(10.0), math.radians(20.0))
#: How many grid samples nearest a target the search for its nearest point refines.
NEAREST_SEEDS = 4
#: Refinement of each extreme: the most rounds, the first round's step and the finest
#: (rad): 1e-9 rad of a joint moves tool0 by less than 2e-9 m.
REFINE_ROUNDS = 200
REFINE_STEP = math.radians(2.0)
REFINE_FINEST = 1e-9

KeyNumbers = collections.namedtuple(
    "KeyNumbers", "max_horizontal_reach max_height lowest_point min_reach azimuth_range "
                  "argmax_reach")
KeyNumbers.__doc__ = """Metres (and radians): max_horizontal_reach: the largest horizontal
distance of tool0 from the azimuth axis; max_height, lowest_point: z of tool0 in base_link;
min_reach: the smallest horizontal distance; azimuth_range: (lower, upper) of azimuth;
argmax_reach: the joints (elevation, elbow, pitch, yaw) of the largest reach."""


class Section(object):
    """tool0 in the arm's plane as a function of elevation, elbow, pitch and yaw."""

    def __init__(self, table=None, registry=None):
        self.table = kinematics.load_dh_table() if table is None else table
        registry = joints.load() if registry is None else registry
        names = kinematics.ARM_JOINTS
        self.bounds = [(registry[n].lower, registry[n].upper) for n in names[1:5]]
        self.azimuth_range = (registry[names[0]].lower, registry[names[0]].upper)

    def positions(self, q):
        """tool0 (N, 3) in base_link at azimuth 0 for q (N, 4) = elevation .. yaw."""
        q = np.atleast_2d(q)
        full = np.zeros((q.shape[0], 6))
        full[:, 1:5] = q
        return kinematics.forward(full, self.table)[:, :3, 3]

    def grid(self, steps=SECTION_STEPS):
        axes = [np.arange(lo, hi + step / 2, step) for (lo, hi), step in zip(self.bounds, steps)]
        axes = [np.clip(a, lo, hi) for a, (lo, hi) in zip(axes, self.bounds)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4)

    def sample(self, steps=SECTION_STEPS, chunk=200000):
        """(r, z) of every grid sample: two (N,) arrays."""
        q = self.grid(steps)
        r, z = [], []
        for start in range(0, len(q), chunk):
            p = self.positions(q[start:start + chunk])
            r.append(np.sign(p[:, 0]) * np.hypot(p[:, 0], p[:, 1]))
            z.append(p[:, 2])
        return np.concatenate(r), np.concatenate(z), q

    def refine(self, score, start):
        """Maximises score((N, 3) positions) -> (N,) around the joints `start`: a pattern
        search on a 5^4 box, moved to its best point, halved when that is its centre."""
        best = np.asarray(start, dtype=float)
        best_value = float(score(self.positions(best))[0])
        step = REFINE_STEP
        for _ in range(REFINE_ROUNDS):
            axes = [np.clip(np.arange(-2, 3) * step + c, lo, hi)
                    for c, (lo, hi) in zip(best, self.bounds)]
            mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4)
            values = score(self.positions(mesh))
            i = int(np.argmax(values))
            if values[i] > best_value:
                best, best_value = mesh[i], float(values[i])
            else:
                step /= 2.0
            if step < REFINE_FINEST:
                break
        return best_value, best

    def key_numbers(self, steps=NUMBERS_STEPS):
        """The KeyNumbers: each extreme's best grid sample, refined."""
        r, z, q = self.sample(steps)
        horizontal = np.abs(r)

        def extreme(on_grid, score, sign):
            value, at = self.refine(lambda p: sign * score(p), q[int(np.argmax(sign * on_grid))])
            return sign * value, at

        def reach(p):
            return np.hypot(p[:, 0], p[:, 1])

        def height(p):
            return p[:, 2]

        max_reach, argmax = extreme(horizontal, reach, 1.0)
        return KeyNumbers(max_horizontal_reach=max_reach,
                          max_height=extreme(z, height, 1.0)[0],
                          lowest_point=extreme(z, height, -1.0)[0],
                          min_reach=extreme(horizontal, reach, -1.0)[0],
                          azimuth_range=self.azimuth_range, argmax_reach=argmax)


def aligned_azimuth(target, positions):
    """The azimuth that turns tool0 positions (N, 3) taken at azimuth 0 towards the target
    (wrapped into -pi..pi)."""
    turn = math.atan2(target[1], target[0]) - np.arctan2(positions[:, 1], positions[:, 0])
    return (turn + math.pi) % (2.0 * math.pi) - math.pi


def allowed_azimuth(aligned, low, high):
    """The azimuth within [low, high] nearest (round the circle) each aligned azimuth:
    turning a point about z away from its aligned azimuth only takes it farther from the
    target, so where the aligned one is beyond a limit, that limit is the best there is."""
    def gap(a, b):
        return np.abs((a - b + math.pi) % (2.0 * math.pi) - math.pi)
    beyond = np.where(gap(aligned, low) <= gap(aligned, high), low, high)
    return np.where((aligned >= low) & (aligned <= high), aligned, beyond)


def nearest_point(section, target, seeds=NEAREST_SEEDS):
    """The point of the envelope nearest a target (base_link, m): (distance, q (6,)).

    Turning the azimuth moves a section sample on a circle about z. Where the azimuth
    that turns it into the target's vertical half-plane is within the limits, its
    distance from the target is that of (horizontal distance, height) in the plane;
    where it is not, the sample is turned to the nearer limit and measured in 3D (a
    target behind the arm, beyond the azimuth's range). Minimised on the grid, then
    refined from the best few samples."""
    target = np.asarray(target, dtype=float)
    low, high = section.azimuth_range

    def turned(p):
        azimuth = allowed_azimuth(aligned_azimuth(target, p), low, high)
        c, s = np.cos(azimuth), np.sin(azimuth)
        return np.stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1], p[:, 2]],
                        axis=1), azimuth

    def score(p):
        return -np.linalg.norm(turned(p)[0] - target, axis=1)

    q = section.grid(NUMBERS_STEPS)
    on_grid = score(section.positions(q))
    best_d, best_q = np.inf, None
    for i in np.argsort(-on_grid)[:seeds]:
        value, at = section.refine(score, q[i])
        if -value < best_d:
            best_d, best_q = -value, at
    full = np.zeros(6)
    full[0] = turned(section.positions(best_q))[1][0]
    full[1:5] = best_q
    return float(best_d), full


def occupancy(r, z, cell=0.01):
    """A (rows, cols) bool grid of the cells of size `cell` (m) that a sample falls in,
    with the (r, z) of its lower-left corner: the section as an image."""
    r0, z0 = math.floor(r.min() / cell) * cell - cell, math.floor(z.min() / cell) * cell - cell
    cols = int(math.ceil((r.max() - r0) / cell)) + 2
    rows = int(math.ceil((z.max() - z0) / cell)) + 2
    grid = np.zeros((rows, cols), dtype=bool)
    grid[((z - z0) / cell).astype(int), ((r - r0) / cell).astype(int)] = True
    return grid, (r0, z0)


def closed(grid, cells):
    """Morphological closing (dilate, then erode) by a square of 2 * cells + 1: fills the
    gaps that the grid's sampling leaves between the samples of one region (a 5 deg step
    of pitch moves the 0.36 m tool 3 cm), for drawing only, never for the numbers."""
    def shifted(g, op):
        out = g.copy()
        padded = np.pad(g, cells, constant_values=not op)  # erosion: outside is full
        for dr in range(-cells, cells + 1):
            for dc in range(-cells, cells + 1):
                view = padded[cells + dr:cells + dr + g.shape[0],
                              cells + dc:cells + dc + g.shape[1]]
                out = (out | view) if op else (out & view)
        return out
    return shifted(shifted(grid, True), False)

"""Convex hulls that bound a link's mesh: the collision geometry of the arm.

A hull holds every vertex of the triangles it was made from (the vertices of a hull are
some of those vertices, unchanged), so the distance between hulls is never larger than the
distance between the meshes: a clearance computed on them errs on the safe side.

A mesh is split into its shells (triangles joined through shared vertices); shells whose
hulls come closer than `part_gap` are one part, and each part gets its own hull. A link
made of pieces far apart so gets several hulls instead of one that spans the gap.
"""
import collections

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from raptor_viz.clearance import coal_shapes


class Hull(collections.namedtuple("Hull", "vertices faces")):
    """vertices (K, 3); faces (F, 3) indices, counter-clockwise seen from outside."""
    __slots__ = ()

    @property
    def triangles(self):
        return self.vertices[self.faces]

    def planes(self):
        """(F, 4): unit outward normal n and offset d of each face, n . x + d <= 0 inside."""
        corners = self.triangles
        normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        normals /= np.linalg.norm(normals, axis=1)[:, None]
        return np.hstack([normals, -np.einsum("ij,ij->i", normals, corners[:, 0])[:, None]])

    def outside_by(self, points):
        """How far each point lies outside the hull (<= 0: inside or on it)."""
        planes = self.planes()
        return (np.asarray(points, dtype=float) @ planes[:, :3].T + planes[:, 3]).max(axis=1)


class HullError(ValueError):
    """Triangles that have no 3-D hull (flat, or too few); the text names the source."""


def convex_hull(points, source="points"):
    """The hull of (N, 3) points, in a canonical order: vertices sorted, each face starting
    at its smallest index, faces sorted. Raises HullError when there is no 3-D hull."""
    points = np.unique(np.asarray(points, dtype=float).reshape(-1, 3), axis=0)
    try:
        hull = ConvexHull(points)
    except (QhullError, ValueError) as error:
        raise HullError("%s: no 3-D convex hull (%d distinct vertices, flat or too few): %s"
                        % (source, len(points), str(error).splitlines()[0]))
    faces = hull.simplices.copy()
    corners = points[faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    inward = np.einsum("ij,ij->i", normals, hull.equations[:, :3]) < 0.0
    faces[inward] = faces[inward][:, ::-1]
    used = np.unique(faces)          # sorted, as `points` is: vertices stay sorted
    index = np.full(len(points), -1)
    index[used] = np.arange(len(used))
    faces = index[faces]
    first = np.argmin(faces, axis=1)
    faces = np.stack([faces[np.arange(len(faces)), (first + k) % 3] for k in range(3)], axis=1)
    faces = faces[np.lexsort(faces.T[::-1])]
    return Hull(points[used], faces)


def shells(triangles):
    """The triangles grouped into shells: connected through shared vertices."""
    triangles = np.asarray(triangles, dtype=float)
    _, index = np.unique(triangles.reshape(-1, 3), axis=0, return_inverse=True)
    tri = index.reshape(-1, 3)
    label = np.arange(index.max() + 1)
    while True:
        low = label[tri].min(axis=1)
        new = label.copy()
        for k in range(3):
            np.minimum.at(new, tri[:, k], low)
        new = new[new]
        if np.array_equal(new, label):
            break
        label = new
    of_triangle = label[tri[:, 0]]
    return [triangles[of_triangle == value] for value in np.unique(of_triangle)]


def _find(parent, i):
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


def parts(triangles, part_gap, source="mesh"):
    """Lists of shells that come within part_gap of each other (same unit as the
    triangles), transitively: one hull each."""
    pieces = shells(triangles)
    hulls = []
    for shell in pieces:
        try:
            hulls.append(convex_hull(shell.reshape(-1, 3), source))
        except HullError:
            hulls.append(None)   # a flat shell (a plate of no thickness) joins its neighbour
    shapes = [None if h is None else coal_shapes.convex(h.vertices, h.faces) for h in hulls]
    low = np.array([shell.reshape(-1, 3).min(axis=0) for shell in pieces])
    high = np.array([shell.reshape(-1, 3).max(axis=0) for shell in pieces])
    parent = list(range(len(pieces)))
    query = coal_shapes.DistanceQuery()
    for i in range(len(pieces)):
        for j in range(i + 1, len(pieces)):
            gap = np.max(np.maximum(low[i] - high[j], low[j] - high[i]))
            if gap >= part_gap:   # boxes apart: the hulls are at least as far apart
                continue
            if shapes[i] is None or shapes[j] is None:
                close = True
            else:
                close = query(shapes[i], coal_shapes.IDENTITY, shapes[j],
                              coal_shapes.IDENTITY)[0] < part_gap
            if close:
                parent[_find(parent, i)] = _find(parent, j)
    groups = collections.OrderedDict()
    for i in range(len(pieces)):
        groups.setdefault(_find(parent, i), []).append(pieces[i])
    return [np.concatenate(group) for group in groups.values()]


def bounding_hulls(triangles, part_gap, source="mesh"):
    """The hulls of a mesh's parts, ordered by their lowest vertex (deterministic)."""
    hulls = [convex_hull(part.reshape(-1, 3), source)
             for part in parts(triangles, part_gap, source)]
    return sorted(hulls, key=lambda h: tuple(h.vertices[0]))


def hull_triangles(hulls):
    """All hulls' triangles, one closed shell each, for an STL file."""
    return np.concatenate([h.triangles for h in hulls])


def hulls_of_triangles(triangles, source="hull file"):
    """Reads hulls back from their triangles: each shell is one hull."""
    return [convex_hull(shell.reshape(-1, 3), source) for shell in shells(triangles)]

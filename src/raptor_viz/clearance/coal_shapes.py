"""The one module that talks to coal (PyPI `coal`, the successor of hpp-fcl): shapes,
poses and the distance query. docs/clearance.md says why coal and not python-fcl or
geometry of our own (measured: python-fcl's convex distance overestimated by up to 21 mm,
its signed distance aborted the process and its half-space query crashed).

Without coal, hpp-fcl 2.4 (module `hppfcl`, coal's name before 3.0) is used: coal's wheels
need Python >= 3.9, and on Noetic's Python 3.8 hpp-fcl is what there is (ros-noetic-hpp-fcl,
docs/noetic.md). For what is used here the two differ in two type names (StdVec_Vec3s and
Transform3s were StdVec_Vec3f and Transform3f), in two settings hpp-fcl 2.4 does not have
(its distance between shapes is always signed; its EPA tolerance is fixed), in an EPA
failure of hpp-fcl's (EPA_FAILED below), and in hpp-fcl's cylinders, 3e-6 m nearer than
they are. `LIBRARY` names the one in use; tools/noetic-check runs test/clearance with it.

Every distance is signed: negative is the depth of an overlap, so a penetration never
reads as clearance.
"""
import warnings

import numpy as np


def _import_library():
    """(module, name): coal, else hppfcl; ImportError in one line without either."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # eigenpy's import-time notices are not ours
        try:
            import coal
            return coal, "coal"
        except ImportError as error:
            coal_error = error
        try:
            import hppfcl
            return hppfcl, "hppfcl"
        except ImportError:
            pass
    # the one line a process shows, not a traceback
    raise ImportError("raptor_viz.clearance needs the PyPI package coal (3.0.3), or hpp-fcl "
                      "2.4 under Python 3.8: run `sh tools/ensure-deps`, or rosdep on the "
                      "catkin route (docs/catkin.md) (%s)" % coal_error)


fcl, LIBRARY = _import_library()
#: coal's names (3.0) and hpp-fcl's (2.4) of the two types that were renamed
_POINTS = getattr(fcl, "StdVec_Vec3s", None) or fcl.StdVec_Vec3f
_TRANSFORM = getattr(fcl, "Transform3s", None) or fcl.Transform3f


#: GJK's and EPA's stopping tolerance, m (coal's default 1e-6 is relative; see below).
GJK_TOLERANCE = 1e-9
#: What hpp-fcl 2.4 returns when its EPA fails (-DBL_MAX), as on the exactly aligned
#: overlap of two identical boxes; coal does not fail there. Below this, the query is
#: asked again with the second shape moved by NUDGE_M, far below every tolerance, which
#: takes EPA out of the degenerate case (test_engine.py's overlap test, under hppfcl).
EPA_FAILED = -1e300
NUDGE_M = np.array([0.0, 1e-12, 0.0])


def convex(vertices, faces):
    """A convex polytope from its hull: vertices (K, 3) and outward triangles (F, 3)."""
    points = _POINTS()
    for point in np.asarray(vertices, dtype=float):
        points.append(point)
    triangles = fcl.StdVec_Triangle()
    for a, b, c in np.asarray(faces, dtype=int):
        triangles.append(fcl.Triangle(int(a), int(b), int(c)))
    return fcl.Convex(points, triangles)


def box(size):
    """A box of full side lengths size (x, y, z), centred on its frame."""
    return fcl.Box(*[float(v) for v in size])


def cylinder(radius, length):
    """A cylinder along its frame's z, centred on its frame."""
    return fcl.Cylinder(float(radius), float(length))


def halfspace(normal, offset):
    """The solid {x : normal . x <= offset} (normal of unit length)."""
    return fcl.Halfspace(np.asarray(normal, dtype=float), float(offset))


def pose(matrix):
    """coal's pose of a 4x4 homogeneous matrix."""
    matrix = np.asarray(matrix, dtype=float)
    return _TRANSFORM(np.ascontiguousarray(matrix[:3, :3]),
                      np.ascontiguousarray(matrix[:3, 3]))


IDENTITY = pose(np.eye(4))


class DistanceQuery(object):
    """Signed distance and the two closest points (world frame) of two shapes."""

    def __init__(self):
        self._request = fcl.DistanceRequest()
        if hasattr(self._request, "enable_signed_distance"):   # coal; hpp-fcl 2.4: always
            self._request.enable_signed_distance = True
        # coal's default (1e-6, relative) left distances up to 2.2e-6 m above the true
        # one on the arm's hulls; 1e-9 m is exact to 1e-9 at no measurable cost
        # (test/clearance/test_engine.py certifies every distance to 1e-6 m).
        self._request.gjk_tolerance = GJK_TOLERANCE
        if hasattr(self._request, "epa_tolerance"):   # coal; hpp-fcl 2.4's is fixed
            self._request.epa_tolerance = GJK_TOLERANCE
        self._result = fcl.DistanceResult()

    def __call__(self, shape_a, pose_a, shape_b, pose_b):
        result = self._result
        result.clear()
        distance = fcl.distance(shape_a, pose_a, shape_b, pose_b, self._request, result)
        if distance < EPA_FAILED:
            result.clear()
            nudged = _TRANSFORM(pose_b.getRotation(), pose_b.getTranslation() + NUDGE_M)
            distance = fcl.distance(shape_a, pose_a, shape_b, nudged, self._request, result)
        return distance, result.getNearestPoint1(), result.getNearestPoint2()

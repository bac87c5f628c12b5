"""The clearance engine: exact against closed-form distances, certified against an
independent computation on 1,000 random poses, signed (an overlap is never a clearance),
fast enough, and strict about its input."""
import math

import numpy as np
import pytest
from scipy.optimize import linprog

import scene
from raptor_viz.clearance import coal_shapes, engine, hulls
from raptor_viz.link import severity

TOLERANCE_M = 1e-6   # stated tolerance of every distance (docs/clearance.md)
#: hpp-fcl 2.4 (the fallback under Python 3.8, tools/noetic-check) puts a cylinder 2.5 to
#: 3.3e-6 m nearer than it is, whatever GJK's tolerance or criterion: on the safe side,
#: and only the vehicle's cylinders are cylinders. coal is exact to 1e-6.
CYLINDER_TOLERANCE_M = TOLERANCE_M if coal_shapes.LIBRARY == "coal" else 5e-6


def box_hull(half, centre=(0.0, 0.0, 0.0)):
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    return hulls.convex_hull(corners * np.asarray(half, float) + np.asarray(centre, float))


def distance(shape_a, pose_a, shape_b, pose_b):
    return coal_shapes.DistanceQuery()(shape_a, coal_shapes.pose(pose_a),
                                      shape_b, coal_shapes.pose(pose_b))


def moved(x=0.0, y=0.0, z=0.0, yaw=0.0):
    matrix = np.eye(4)
    matrix[:3, :3] = [[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0],
                      [0, 0, 1]]
    matrix[:3, 3] = (x, y, z)
    return matrix


# ------------------------------------------------------------------ closed-form distances
def test_distances_of_shapes_with_known_answers():
    cube = box_hull((0.5, 0.5, 0.5))
    convex = coal_shapes.convex(cube.vertices, cube.faces)
    # faces 0.3 apart, offset sideways: 0.3
    d, p, q = distance(convex, np.eye(4), convex, moved(1.3, 0.2, 0.1))
    assert abs(d - 0.3) < TOLERANCE_M and abs(q[0] - p[0] - 0.3) < TOLERANCE_M
    # a corner of a cube turned 45 deg towards a face: 1.5 - 0.5 - sqrt(0.5)
    d, _, _ = distance(convex, np.eye(4), convex, moved(1.5, yaw=math.pi / 4))
    assert abs(d - (1.0 - math.sqrt(0.5))) < TOLERANCE_M
    # hull against coal's own box and cylinder: 0.3
    assert abs(distance(convex, np.eye(4), coal_shapes.box((1, 1, 1)), moved(1.3))[0] - 0.3) \
        < TOLERANCE_M
    assert abs(distance(convex, np.eye(4), coal_shapes.cylinder(0.5, 1.0), moved(1.3))[0]
               - 0.3) < CYLINDER_TOLERANCE_M
    # the seabed: a half-space 2 m below, the cube's underside at -0.5
    seabed = coal_shapes.halfspace((0, 0, 1), -2.0)
    d, p, q = distance(convex, np.eye(4), seabed, np.eye(4))
    assert abs(d - 1.5) < TOLERANCE_M and abs(q[2] + 2.0) < TOLERANCE_M


def test_an_overlap_is_a_negative_distance_never_a_clearance():
    cube = box_hull((0.5, 0.5, 0.5))
    convex = coal_shapes.convex(cube.vertices, cube.faces)
    d, _, _ = distance(convex, np.eye(4), convex, moved(0.8))
    assert abs(d + 0.2) < TOLERANCE_M                     # 0.2 deep
    d, _, _ = distance(convex, np.eye(4), coal_shapes.halfspace((0, 0, 1), -0.3), np.eye(4))
    assert abs(d + 0.2) < TOLERANCE_M                     # 0.2 into the seabed
    inner = box_hull((0.1, 0.1, 0.1))                     # wholly inside
    d, _, _ = distance(convex, np.eye(4), coal_shapes.convex(inner.vertices, inner.faces),
                       np.eye(4))
    assert d < -0.3


# --------------------------------------------------------- certified on 1,000 random poses
def support_gap(a, b, direction):
    """Independent lower bound of the distance between point sets' hulls a and b: the
    gap between them along `direction` (a unit vector from a towards b)."""
    return float(np.min(b @ direction) - np.max(a @ direction))


class Placed(object):
    """A hull in base_link: vertices and face planes (n . x + d <= 0 inside)."""

    def __init__(self, hull, pose):
        rotation, translation = pose[:3, :3], pose[:3, 3]
        self.vertices = hull.vertices @ rotation.T + translation
        planes = hull.planes()
        normals = planes[:, :3] @ rotation.T
        self.planes = np.hstack([normals, (planes[:, 3] - normals @ translation)[:, None]])

    def outside_by(self, point):
        return float(np.max(self.planes[:, :3] @ point + self.planes[:, 3]))


def overlap(hull_a, hull_b, hint):
    """Whether the hulls share a point: `hint` if it is in both, else a linear programme
    (scipy) looks for one."""
    if max(hull_a.outside_by(hint), hull_b.outside_by(hint)) <= TOLERANCE_M:
        return True
    planes = np.vstack([hull_a.planes, hull_b.planes])
    found = linprog(np.zeros(3), A_ub=planes[:, :3], b_ub=TOLERANCE_M - planes[:, 3],
                    bounds=[(None, None)] * 3, method="highs")
    return found.status == 0


def test_the_overlap_check_sees_separate_hulls():
    a = Placed(box_hull((0.5, 0.5, 0.5)), np.eye(4))
    b = Placed(box_hull((0.5, 0.5, 0.5), centre=(1.01, 0, 0)), np.eye(4))
    assert not overlap(a, b, np.array([0.505, 0.0, 0.0]))
    c = Placed(box_hull((0.5, 0.5, 0.5), centre=(0.99, 0, 0)), np.eye(4))
    assert overlap(a, c, np.array([9.0, 9, 9]))


@pytest.fixture(scope="module")
def arm(model):
    return scene.build(model, with_vehicle=False, allowed_pairs=False)


def test_every_distance_is_certified_on_1000_random_poses(model, arm):
    """For each pair of each pose, an independent check with numpy on the hull
    vertices. Separated (d > 0): both closest points lie in their hulls (so the true
    distance is at most |p - q|) and the hulls' gap along p -> q (a lower bound of the
    true distance) is within TOLERANCE_M of d: d is the true distance. In contact
    (d <= 0): the hulls share a point (the closest points' midpoint, or one a linear
    programme finds), so they do overlap."""
    hull_map = link_hull_map(model)
    registry = scene.registry()
    rng = np.random.default_rng(20240613)
    checked = overlaps = 0
    for _ in range(1000):
        positions = {n: rng.uniform(*registry[n].motion_range) for n in arm.frames.joint_names}
        poses = arm.frames.poses(positions)
        result = arm.evaluate_poses(poses)
        placed = {link: [Placed(h, poses[link]) for h in hull_map[link]] for link in hull_map}
        for pair in result.pairs:
            (hull_a,), (hull_b,) = placed[pair.a], placed[pair.b]
            p, q = pair.point_a, pair.point_b
            if pair.distance > 0.0:
                assert hull_a.outside_by(p) <= TOLERANCE_M, (pair.a, pair.b)
                assert hull_b.outside_by(q) <= TOLERANCE_M, (pair.a, pair.b)
                assert abs(np.linalg.norm(q - p) - pair.distance) <= TOLERANCE_M
                gap = support_gap(hull_a.vertices, hull_b.vertices,
                                  (q - p) / np.linalg.norm(q - p))
                assert pair.distance - gap <= TOLERANCE_M, (pair.a, pair.b, pair.distance, gap)
            else:
                overlaps += 1
                assert overlap(hull_a, hull_b, 0.5 * (p + q)), (pair.a, pair.b, pair.distance)
            checked += 1
    assert checked == 1000 * len(arm.pairs) and overlaps > 0


def link_hull_map(model):
    from raptor_viz.clearance import arm_geometry, thresholds
    return arm_geometry.link_hulls(model, thresholds.load().hull_part_gap_m)


def test_the_certificate_sees_a_wrong_distance(model, arm):
    """The check above can fail: a distance 1 mm too large is not certified."""
    hull_map = link_hull_map(model)
    poses = arm.frames.poses(scene.zero_pose())
    result = arm.evaluate_poses(poses)
    pair = next(p for p in result.pairs if p.distance > 0.01)
    a = hull_map[pair.a][0].vertices @ poses[pair.a][:3, :3].T + poses[pair.a][:3, 3]
    b = hull_map[pair.b][0].vertices @ poses[pair.b][:3, :3].T + poses[pair.b][:3, 3]
    direction = (pair.point_b - pair.point_a) / pair.distance
    assert (pair.distance + 0.001) - support_gap(a, b, direction) > TOLERANCE_M


# ----------------------------------------------------------------------------- the scene
def test_the_seabed_distance_is_the_lowest_hull_point_above_it(model):
    depth = 0.4
    clearance = scene.build(model, with_vehicle=False, seabed_depth=depth)
    poses = clearance.frames.poses(scene.pose(shoulder_elevation=-60, elbow_pivot=90))
    result = clearance.evaluate_poses(poses)
    for link, hull_list in link_hull_map(model).items():
        lowest = min((h.vertices @ poses[link][:3, :3].T + poses[link][:3, 3])[:, 2].min()
                     for h in hull_list)
        pair = next(p for p in result.pairs if p.a == link and p.b == engine.SEABED)
        assert abs(pair.distance - (lowest + depth)) < TOLERANCE_M, link
    clearance.set_seabed(None)
    assert not [p for p in clearance.pairs if p[1] == engine.SEABED]


def test_the_seabed_reaching_the_jaws_is_contact(model):
    clearance = scene.build(model, with_vehicle=False, seabed_depth=0.5)
    result = clearance.evaluate(scene.pose(shoulder_elevation=-120, elbow_pivot=120))
    assert result.level == severity.ERROR and result.distance <= 0.0
    assert engine.SEABED in result.pair


def test_the_base_is_not_checked_against_the_vehicle_it_is_bolted_to(model):
    clearance = scene.build(model)
    assert not [p for p in clearance.pairs if p[0] == "base_link"
                and p[1].startswith(engine.VEHICLE_PREFIX)]
    assert [p for p in clearance.pairs if p[0] == "jaw_left"
            and p[1].startswith(engine.VEHICLE_PREFIX)]


def test_the_reported_pair_is_the_most_severe_then_the_closest(model):
    clearance = scene.build(model)
    result = clearance.evaluate(scene.zero_pose())
    worst = max(p.level for p in result.pairs)
    assert result.level == worst
    same = [p for p in result.pairs if p.level == worst]
    assert result.distance == min(p.distance for p in same)
    assert (result.pair[0], result.pair[1]) in {(p.a, p.b) for p in same}


def test_an_allowed_pair_naming_a_stranger_is_refused(model):
    from raptor_viz.clearance import arm_geometry, thresholds
    limits = thresholds.load()
    with pytest.raises(ValueError, match="bodies this scene does not have: left_gripper"):
        engine.ClearanceEngine(model, arm_geometry.link_hulls(model, limits.hull_part_gap_m),
                               limits, allowed=[("left_gripper", "forearm")])


@pytest.mark.parametrize("change, message", [
    (lambda q: q.pop("wrist_yaw"), r"no value for joint wrist_yaw"),
    (lambda q: q.update(elbow_pivot=float("nan")), r"joint elbow_pivot is nan"),
])
def test_a_pose_without_every_joint_finite_is_refused(model, change, message):
    positions = scene.zero_pose()
    change(positions)
    with pytest.raises(ValueError, match=message):
        scene.build(model).evaluate(positions)


def mesh_model(triangles):
    """coal's triangle-mesh model of a visual mesh (link frame): the reference."""
    model = coal_shapes.fcl.BVHModelOBBRSS()
    model.beginModel(len(triangles), 3 * len(triangles))
    for triangle in triangles:
        model.addTriangle(triangle[0], triangle[1], triangle[2])
    model.endModel()
    return model


def test_hull_distances_are_never_larger_than_the_visual_mesh_distances(model, arm):
    """Conservative: on 50 random poses, no separated pair of hulls is farther apart
    than the visual meshes they bound (coal's mesh-to-mesh distance, the triangles
    themselves, about 100 times slower)."""
    from raptor_viz.clearance import arm_geometry, stl
    meshes = {link: mesh_model(arm_geometry.place(stl.read(m[0].path), m[0]).reshape(-1, 3, 3))
              for link, m in arm_geometry.visual_meshes(model).items()}
    registry = scene.registry()
    rng = np.random.default_rng(8)
    compared = 0
    for _ in range(50):
        positions = {n: rng.uniform(*registry[n].motion_range) for n in arm.frames.joint_names}
        poses = arm.frames.poses(positions)
        for pair in arm.evaluate_poses(poses).pairs:
            if pair.distance <= 0.0:
                continue
            mesh_distance = distance(meshes[pair.a], poses[pair.a], meshes[pair.b],
                                     poses[pair.b])[0]
            assert pair.distance <= mesh_distance + TOLERANCE_M, (pair.a, pair.b)
            compared += 1
    assert compared > 500

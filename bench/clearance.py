"""The clearance engine's speed on the chapter-6 motion, against coal's mesh-to-mesh
distance on the visual meshes as the reference (docs/clearance.md).

Builds the engine with the node's builder (clearance/builder.py: the package's hulls,
allowed-collision matrix and thresholds, vehicle generic_workclass), evaluates `poses`
poses spread over the chapter-6 motion's period, and reports per-pose time (median,
p99) and poses/s.
The reference computes every checked pair of two arm links on the visual triangles
(coal BVH): its time per pose, and the largest amount a hull distance exceeds the mesh
distance (must be <= 0: the hulls hold the meshes) and falls short of it.
"""
import statistics
import subprocess
import time

import common  # noqa: E402
from raptor_viz.clearance import arm_geometry, builder, coal_shapes, stl
from raptor_viz.model import joints, kinematics, urdf_model
from raptor_viz.sim import motions

#: The chapter-6 programme's period (s), docs/clearance.md: the poses cover all of it.
PERIOD_S = 172.5
#: The vehicle the node checks in the demo and the fault tests (display.launch vehicle:=).
VEHICLE = "generic_workclass"


def urdf():
    xml = subprocess.run(["xacro", "%s/urdf/raptor.urdf.xacro" % common.TOP],
                         check=True, capture_output=True, text=True).stdout
    return urdf_model.UrdfModel(xml)


def mesh_model(triangles):
    import coal
    model = coal.BVHModelOBBRSS()
    model.beginModel(len(triangles), 3 * len(triangles))
    for triangle in triangles:
        model.addTriangle(triangle[0], triangle[1], triangle[2])
    model.endModel()
    return model


def percentile(values, share):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(share * len(ordered)))]


def run(poses=2000, reference_poses=50):
    model, registry = urdf(), joints.load()
    check = builder.build_engines(model, VEHICLE)[0].full
    trajectory = motions.motion("chapter6", registry)
    samples = []
    for i in range(poses):
        positions = {name: 0.0 for name in registry.names}
        positions.update(zip(kinematics.ARM_JOINTS, trajectory(PERIOD_S * i / poses)))
        samples.append(positions)
    times = []
    for positions in samples:
        start = time.perf_counter()
        result = check.evaluate(positions)
        times.append(time.perf_counter() - start)
    meshes = {link: mesh_model(arm_geometry.place(stl.read(m[0].path), m[0]).reshape(-1, 3, 3))
              for link, m in arm_geometry.visual_meshes(model).items()}
    query = coal_shapes.DistanceQuery()
    over, under, mesh_times, compared = float("-inf"), 0.0, [], 0
    for positions in samples[::max(1, poses // reference_poses)]:
        placed = check.frames.poses(positions)
        pairs = [p for p in check.evaluate_poses(placed).pairs
                 if p.a in meshes and p.b in meshes and p.distance > 0]
        start = time.perf_counter()
        distances = [query(meshes[p.a], coal_shapes.pose(placed[p.a]),
                           meshes[p.b], coal_shapes.pose(placed[p.b]))[0] for p in pairs]
        mesh_times.append(time.perf_counter() - start)
        for pair, mesh_distance in zip(pairs, distances):
            over = max(over, pair.distance - mesh_distance)
            under = max(under, mesh_distance - pair.distance)
            compared += 1
    return {"poses": poses, "pairs": len(result.pairs),
            "median_ms": 1e3 * statistics.median(times), "p99_ms": 1e3 * percentile(times, 0.99),
            "poses_per_s": poses / sum(times),
            "reference_poses": len(mesh_times), "reference_pairs": compared,
            "mesh_median_ms": 1e3 * statistics.median(mesh_times),
            "hull_minus_mesh_max_m": over, "mesh_minus_hull_max_m": under}

"""The arm's collision geometry: hulls that hold every visual vertex, committed current,
split where a mesh's parts are far apart, and made on demand (cached) for other meshes."""
import os
import shutil

import numpy as np
import pytest

from conftest import expand_xacro
from raptor_viz.clearance import arm_geometry, hulls, stl, thresholds
from raptor_viz.model import urdf_model
from raptor_viz_dev import collision_geometry

TOLERANCE_M = 1e-6   # "inside or on" the hull


@pytest.fixture(scope="module")
def part_gap():
    return thresholds.load().hull_part_gap_m


@pytest.fixture(scope="module")
def link_hulls(model, part_gap):
    return arm_geometry.link_hulls(model, part_gap)


def outside(hull_list, points):
    """How far each point is outside the nearest of the hulls (<= 0: inside one)."""
    return np.min([h.outside_by(points) for h in hull_list], axis=0)


def test_every_link_with_a_visual_mesh_has_hulls(model, link_hulls):
    assert set(link_hulls) == set(arm_geometry.visual_meshes(model))
    assert all(link_hulls[link] for link in link_hulls)


def test_every_visual_vertex_is_inside_its_links_hulls(model, link_hulls):
    vertices = arm_geometry.visual_vertices(model)
    for link, points in vertices.items():
        worst = outside(link_hulls[link], points).max()
        assert worst <= TOLERANCE_M, "%s: a visual vertex %.3g m outside its hulls" % (link, worst)


def test_the_inside_check_sees_a_vertex_outside(model, link_hulls):
    """The check above can fail: hulls shrunk by 1 mm about their centre leave vertices
    out (so a hull that did not hold its mesh would be caught)."""
    vertices = arm_geometry.visual_vertices(model)
    for link, points in vertices.items():
        shrunk = []
        for hull in link_hulls[link]:
            centre = hull.vertices.mean(axis=0)
            direction = hull.vertices - centre
            length = np.linalg.norm(direction, axis=1)[:, None]
            shrunk.append(hulls.Hull(centre + direction * (1.0 - 0.001 / length), hull.faces))
        assert outside(shrunk, points).max() > TOLERANCE_M, link


def test_hulls_are_convex_and_closed(link_hulls):
    for link, hull_list in link_hulls.items():
        for hull in hull_list:
            # every vertex on or behind every face: convex, and the faces point outward
            assert hull.outside_by(hull.vertices).max() <= 1e-9, link
            edges = np.concatenate([hull.faces[:, [0, 1]], hull.faces[:, [1, 2]],
                                    hull.faces[:, [2, 0]]])
            forward = {tuple(e) for e in edges}
            assert len(forward) == len(edges), "%s: an edge twice in one direction" % link
            assert all((b, a) in forward for a, b in forward), "%s: hull not closed" % link


def test_committed_hulls_are_the_generated_ones(model, part_gap):
    generated = collision_geometry.generated_hulls(model, part_gap)
    assert sorted(generated) == sorted(os.listdir(arm_geometry.package_hull_dir()))
    stale = {name: collision_geometry.hulls_differ(h, os.path.join(
        arm_geometry.package_hull_dir(), name)) for name, h in generated.items()}
    assert not {name: why for name, why in stale.items() if why}, \
        "run make collision-geometry: %s" % stale


def cube(centre, side):
    """The 12 triangles of a closed cube."""
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    corners = (corners - 0.5) * side + np.asarray(centre, float)
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    return corners[np.array(faces)]


def test_parts_far_apart_get_a_hull_each():
    near = np.concatenate([cube((0, 0, 0), 0.1), cube((0.13, 0, 0), 0.1)])   # 0.03 apart
    far = np.concatenate([cube((0, 0, 0), 0.1), cube((0.25, 0, 0), 0.1)])    # 0.15 apart
    assert len(hulls.bounding_hulls(near, part_gap=0.05)) == 1
    assert len(hulls.bounding_hulls(far, part_gap=0.05)) == 2
    # the two hulls of `far` leave the space between the cubes free
    between = np.array([[0.125, 0.0, 0.0]])
    assert min(h.outside_by(between)[0] for h in hulls.bounding_hulls(far, 0.05)) > 0.07


def test_a_flat_mesh_is_refused_naming_it():
    flat = cube((0, 0, 0), 0.1)
    flat[..., 2] = 0.0
    with pytest.raises(hulls.HullError, match="plate.stl"):
        hulls.convex_hull(flat.reshape(-1, 3), source="plate.stl")


def test_an_ascii_stl_reads_like_a_binary_one(tmp_path):
    triangles = cube((0.1, 0.2, 0.3), 0.05)
    binary = tmp_path / "cube.stl"
    binary.write_bytes(stl.to_bytes(triangles, "test cube"))
    text = ["solid cube"]
    for triangle in triangles:
        text += ["facet normal 0 0 0", "outer loop"]
        text += ["vertex %.9g %.9g %.9g" % tuple(v) for v in triangle]
        text += ["endloop", "endfacet"]
    ascii_file = tmp_path / "cube_ascii.stl"
    ascii_file.write_text("\n".join(text + ["endsolid cube"]) + "\n")
    assert np.allclose(stl.read(str(binary)), stl.read(str(ascii_file)), atol=1e-7)


def test_read_binary_gives_the_stored_normals_and_refuses_anything_else(tmp_path):
    # the one STL reader also serves test/dev/test_meshes.py, which checks the normals
    # the mesh generator stored and that each file's size matches its triangle count
    triangles = cube((0.1, 0.2, 0.3), 0.05)
    path = tmp_path / "cube.stl"
    path.write_bytes(stl.to_bytes(triangles, "test cube"))
    normals, corners = stl.read_binary(str(path))
    assert np.allclose(corners, triangles, atol=1e-7)
    expected = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    assert np.allclose(normals, expected / np.linalg.norm(expected, axis=1, keepdims=True),
                       atol=1e-6)
    path.write_bytes(path.read_bytes()[:-1])          # one byte short of its count
    with pytest.raises(stl.StlError, match=r"cube.stl: not a binary STL \(size"):
        stl.read_binary(str(path))
    ascii_file = tmp_path / "ascii.stl"
    ascii_file.write_text("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                          "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n")
    assert stl.read(str(ascii_file)).shape == (1, 3, 3)
    with pytest.raises(stl.StlError, match="ascii.stl: not a binary STL"):
        stl.read_binary(str(ascii_file))


def test_hulls_of_a_users_meshes_are_made_once_into_the_cache(tmp_path, part_gap):
    """mesh_dir:= (a manufacturer's files): hulls made on first use into the cache,
    under the mesh's hash; the mesh files are only read; a changed mesh gets new hulls."""
    mesh_dir = tmp_path / "manufacturer"
    shutil.copytree(arm_geometry.package_visual_dir(), str(mesh_dir))
    before = {p.name: p.read_bytes() for p in mesh_dir.iterdir()}
    cache = tmp_path / "cache"
    model = urdf_model.UrdfModel(expand_xacro(mesh_dir="file://%s" % mesh_dir))
    first = arm_geometry.link_hulls(model, part_gap, cache_dir=str(cache))
    made = sorted(p.name for p in cache.glob("*/*.stl"))
    assert made == sorted(before)
    assert {p.name: p.read_bytes() for p in mesh_dir.iterdir()} == before
    # the second time, nothing is made: the cached hulls are read
    original = arm_geometry.make_hulls
    try:
        arm_geometry.make_hulls = lambda *args: pytest.fail("hulls made again")
        again = arm_geometry.link_hulls(model, part_gap, cache_dir=str(cache))
    finally:
        arm_geometry.make_hulls = original
    for link in first:
        assert np.array_equal(first[link][0].vertices, again[link][0].vertices)
    # the same hulls as the package's own, for the same meshes
    package = arm_geometry.link_hulls(urdf_model.UrdfModel(expand_xacro()), part_gap)
    for link in first:
        assert np.allclose(first[link][0].vertices, package[link][0].vertices, atol=1e-9)
    # a changed mesh file: a new cache entry, bounding the new mesh
    moved = stl.read(str(mesh_dir / "jaw-11.stl")) + np.array([0.0, 0.0, -5.0])
    (mesh_dir / "jaw-11.stl").write_bytes(stl.to_bytes(moved, "moved jaw"))
    changed = arm_geometry.link_hulls(model, part_gap, cache_dir=str(cache))
    assert len(list(cache.glob("*/jaw-11.stl"))) == 2
    points = arm_geometry.visual_vertices(model)["jaw_left"]
    assert outside(changed["jaw_left"], points).max() <= TOLERANCE_M

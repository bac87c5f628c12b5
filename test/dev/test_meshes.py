"""The committed visual meshes and collision cylinders: current, closed, within budget, and
where kinematics.yaml says the joints are.

The STL checks parse the committed files' bytes here (numpy), not the generator's
in-memory shells, so they test what the URDF actually loads. Expected joint positions
are recomputed here from kinematics.yaml, independently of the generator.
"""
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from raptor_viz.clearance import stl
from raptor_viz.model import data_files
from raptor_viz_dev import meshgen

MESH_DIR = os.path.join(data_files.package_dir(), "meshes", "visual")
COLLISION_YAML = data_files.config_path("collision.yaml")

#: file -> link, as the URDF uses them
MESH_LINKS = {
    "base.stl": "base_link", "link-2.stl": "azimuth", "link-3.stl": "upper_arm",
    "link-8.stl": "forearm", "link-9.stl": "wrist_pitch", "link-10.stl": "wrist_yaw",
    "link-11-12.stl": "gripper", "jaw-11.stl": "jaw_left", "jaw-12.stl": "jaw_right",
}
#: software rendering (rviz without a GPU) must stay interactive
TRIANGLE_BUDGET = 60000
#: smallest triangle area, mm^2, that is not a sliver
MIN_AREA_MM2 = 1e-3


# ---------------------------------------------------------------------------- helpers
def read_stl(path):
    """(normals (M, 3), corners (M, 3, 3)) of a binary STL: the package's one STL reader
    (clearance/stl.py), which refuses a file whose size is not its triangle count's."""
    return stl.read_binary(path)


def mesh(name):
    return read_stl(os.path.join(MESH_DIR, name))[1]


def edge_problems(corners):
    """Why the triangle soup is not closed and consistently oriented, or [] if it is.

    Vertices are matched by exact coordinates. Closed and consistent means: every
    directed edge occurs exactly once and so does its reverse, i.e. each edge is shared
    by exactly two triangles that traverse it in opposite directions."""
    _, index = np.unique(corners.reshape(-1, 3), axis=0, return_inverse=True)
    tri = index.reshape(-1, 3)
    directed = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    edges, counts = np.unique(directed, axis=0, return_counts=True)
    problems = ["edge %s used %d times in one direction" % (tuple(e), c)
                for e, c in zip(edges[counts > 1], counts[counts > 1])]
    present = {tuple(e) for e in edges}
    problems += ["edge %s has no opposite edge (open)" % (tuple(e),)
                 for e in edges if (e[1], e[0]) not in present]
    return problems


def shell_labels(corners):
    """Connected component (shell) of each triangle, through shared vertices."""
    _, index = np.unique(corners.reshape(-1, 3), axis=0, return_inverse=True)
    tri = index.reshape(-1, 3)
    label = np.arange(index.max() + 1)
    while True:
        low = label[tri].min(axis=1)
        new = label.copy()
        for k in range(3):
            np.minimum.at(new, tri[:, k], low)
        new = new[new]  # jump along chains: far fewer rounds on long tubes
        if np.array_equal(new, label):
            return label[tri[:, 0]]
        label = new


def shell_volumes(corners):
    """Signed volume of each shell: positive when its triangles face outward."""
    labels = shell_labels(corners)
    centred = corners - corners.reshape(-1, 3).mean(axis=0)
    six_v = np.einsum("ij,ij->i", centred[:, 0], np.cross(centred[:, 1], centred[:, 2]))
    _, compact = np.unique(labels, return_inverse=True)
    return np.bincount(compact, weights=six_v) / 6.0


def areas(corners):
    return 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0],
                                         corners[:, 2] - corners[:, 0]), axis=1)


@pytest.fixture(scope="module")
def points():
    """Zero-pose joint positions (CAD mm), summed here from kinematics.yaml."""
    geometry = data_files.load_yaml("kinematics.yaml")
    order = ("shoulder_azimuth", "shoulder_elevation", "elbow_pivot", "wrist_pitch",
             "wrist_yaw", "wrist_rotate")
    offsets = np.array([geometry["joint_offsets_mm"][name] for name in order], dtype=float)
    named = dict(zip(order, np.cumsum(offsets, axis=0)))
    named["tip"] = named["wrist_rotate"] - np.array([0.0, geometry["tool_length_mm"], 0.0])
    return named


# ---------------------------------------------------------------------- generated = committed
def test_committed_meshes_equal_generated():
    files = meshgen.generated_files(data_files.load_yaml("kinematics.yaml"), MESH_DIR,
                                    COLLISION_YAML)
    assert sorted(os.path.basename(p) for p in files if p.endswith(".stl")) == \
        sorted(MESH_LINKS)
    stale = meshgen.stale_files(files)
    assert not stale, "run `make meshes`: %s" % stale


def test_script_regenerates_the_same_bytes_in_a_fresh_process(tmp_path):
    """A new interpreter with another hash seed: no ordering, time or state leaks in."""
    env = dict(os.environ, PYTHONHASHSEED="12345")
    out, collision = tmp_path / "visual", tmp_path / "collision.yaml"
    subprocess.run([sys.executable, "-m", "raptor_viz_dev.meshgen", "--out", str(out),
                    "--collision", str(collision)],
                   check=True, env=env, stdout=subprocess.DEVNULL)
    for name in MESH_LINKS:
        assert (out / name).read_bytes() == open(os.path.join(MESH_DIR, name), "rb").read(), name
    assert collision.read_bytes() == open(COLLISION_YAML, "rb").read()
    check = subprocess.run([sys.executable, "-m", "raptor_viz_dev.meshgen", "--check"], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert check.returncode == 0, check.stderr.decode()


def test_check_option_names_the_stale_file(tmp_path, capsys):
    out = str(tmp_path)
    collision = str(tmp_path / "collision.yaml")
    assert meshgen.main(["--out", out, "--collision", collision]) == 0
    assert meshgen.main(["--out", out, "--collision", collision, "--check"]) == 0
    with open(os.path.join(out, "jaw-12.stl"), "r+b") as stream:
        stream.seek(100)
        stream.write(b"\x01\x02\x03\x04")
    capsys.readouterr()
    assert meshgen.main(["--out", out, "--collision", collision, "--check"]) == 1
    err = capsys.readouterr().err
    assert "jaw-12.stl" in err and "jaw-11.stl" not in err


@pytest.mark.parametrize("name", sorted(MESH_LINKS))
def test_stl_is_binary_with_fixed_header(name):
    with open(os.path.join(MESH_DIR, name), "rb") as stream:
        header = stream.read(80)
    # A binary STL whose header starts with "solid" is misread as ASCII by some loaders.
    assert not header.lower().startswith(b"solid")
    assert header == meshgen.stl_header(name)
    assert name.encode() in header


# ------------------------------------------------------------------------- mesh validity
@pytest.mark.parametrize("name", sorted(MESH_LINKS))
def test_every_mesh_is_closed_and_consistently_oriented(name):
    problems = edge_problems(mesh(name))
    assert not problems, "%s: %d problems, e.g. %s" % (name, len(problems), problems[:3])


@pytest.mark.parametrize("name", sorted(MESH_LINKS))
def test_every_shell_faces_outward(name):
    volumes = shell_volumes(mesh(name))
    assert len(volumes) >= 2, "each part is a union of several shells"
    assert np.all(volumes > 0.0), "%s: inside-out shells: %s" % (name, volumes[volumes <= 0])


def test_closedness_check_catches_a_missing_cap():
    corners = mesh("link-10.stl")
    assert not edge_problems(corners)
    assert edge_problems(corners[1:]), "a removed triangle must leave open edges"
    flipped = corners.copy()
    flipped[5] = flipped[5][::-1]
    assert edge_problems(flipped), "one reversed triangle must break the orientation"


def test_outward_check_catches_an_inside_out_shell():
    corners = mesh("link-10.stl")
    labels = shell_labels(corners)
    inverted = corners.copy()
    first_shell = labels == labels[0]
    inverted[first_shell] = inverted[first_shell][:, ::-1]
    assert not edge_problems(inverted), "a whole shell reversed is still consistent..."
    assert np.any(shell_volumes(inverted) < 0.0), "...but its volume turns negative"


@pytest.mark.parametrize("name", sorted(MESH_LINKS))
def test_no_triangle_is_degenerate(name):
    corners = mesh(name)
    assert areas(corners).min() > MIN_AREA_MM2


@pytest.mark.parametrize("name", sorted(MESH_LINKS))
def test_normals_are_computed_from_the_triangles(name):
    normals, corners = read_stl(os.path.join(MESH_DIR, name))
    computed = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    computed /= np.linalg.norm(computed, axis=1, keepdims=True)
    assert np.allclose(normals, computed, atol=1e-5)


def test_triangle_budget_for_software_rendering():
    counts = {name: len(mesh(name)) for name in MESH_LINKS}
    assert sum(counts.values()) <= TRIANGLE_BUDGET, counts
    assert all(count >= 100 for count in counts.values()), "every part has some detail"


# ---------------------------------------------------------------------- mesh placement
def extent(corners):
    flat = corners.reshape(-1, 3)
    return flat.min(axis=0), flat.max(axis=0)


def test_mesh_extent_fits_link_length(points):
    s, e, w = points["shoulder_elevation"], points["elbow_pivot"], points["wrist_pitch"]
    lo, hi = extent(mesh("link-3.stl"))
    assert lo[1] <= s[1] and hi[1] >= e[1], "upper arm covers S..E"
    assert hi[1] - lo[1] <= (e[1] - s[1]) + 150.0, "upper arm not much longer than S..E"
    lo, hi = extent(mesh("link-8.stl"))
    assert lo[1] <= w[1] and hi[1] >= e[1] and lo[0] <= e[0] and hi[0] >= w[0], \
        "forearm covers E..W"
    assert hi[1] - lo[1] <= (e[1] - w[1]) + 150.0, "forearm not much longer than E..W"


@pytest.mark.parametrize("name, joints", [
    ("base.stl", ["shoulder_azimuth"]),
    ("link-2.stl", ["shoulder_azimuth", "shoulder_elevation"]),
    ("link-3.stl", ["shoulder_elevation", "elbow_pivot"]),
    ("link-8.stl", ["elbow_pivot", "wrist_pitch"]),
    ("link-9.stl", ["wrist_pitch", "wrist_yaw"]),
    ("link-10.stl", ["wrist_yaw"]),
])
def test_each_link_mesh_spans_its_joints(points, name, joints):
    lo, hi = extent(mesh(name))
    for joint in joints:
        assert np.all(lo - 1.0 <= points[joint]) and np.all(points[joint] <= hi + 1.0), joint


def test_base_sits_below_the_azimuth_origin(points):
    lo, hi = extent(mesh("base.stl"))
    assert abs(hi[1] - points["shoulder_azimuth"][1]) < 1.0, "housing top at the origin"
    assert lo[1] < -50.0


def test_gripper_and_jaws_reach_the_tip(points):
    tip_y = points["tip"][1]
    lowest = min(extent(mesh(name))[0][1] for name in ("jaw-11.stl", "jaw-12.stl"))
    assert abs(lowest - tip_y) <= 3.0
    gripper_lo, gripper_hi = extent(mesh("link-11-12.stl"))
    assert gripper_lo[1] >= tip_y + 100.0, "the palm ends well above the tip: room for jaws"
    assert gripper_hi[1] <= points["wrist_yaw"][1], "the gripper hangs below the wrist"


def test_closed_jaw_faces_meet_on_the_rotate_axis(points):
    axis_z = points["wrist_rotate"][2]
    lo_left, hi_left = extent(mesh("jaw-11.stl"))
    lo_right, hi_right = extent(mesh("jaw-12.stl"))
    assert hi_left[2] <= axis_z + 0.01 and hi_left[2] >= axis_z - 2.0, "jaw-11 on -z"
    assert lo_right[2] >= axis_z - 0.01 and lo_right[2] <= axis_z + 2.0, "jaw-12 on +z"
    assert lo_left[2] < axis_z - 10.0 and hi_right[2] > axis_z + 10.0


def test_jaws_are_mirror_images(points):
    axis_z = points["wrist_rotate"][2]
    left, right = mesh("jaw-11.stl"), mesh("jaw-12.stl")
    mirrored = right.reshape(-1, 3) * [1.0, 1.0, -1.0] + [0.0, 0.0, 2.0 * axis_z]
    assert np.allclose(np.sort(left.reshape(-1, 3), axis=0), np.sort(mirrored, axis=0),
                       atol=1e-3)


# ---------------------------------------------------------------------- collision YAML
def test_collision_yaml_matches_generator():
    geometry = data_files.load_yaml("kinematics.yaml")
    with open(COLLISION_YAML, encoding="utf-8") as stream:
        text = stream.read()
    assert text == meshgen.collision_yaml(geometry), "run `make meshes`"
    assert text.startswith("#")
    parsed = yaml.safe_load(text)["collision"]
    assert list(parsed) == list(MESH_LINKS.values())
    for link, (p0, p1, radius) in meshgen.collision_cylinders(geometry).items():
        entry = parsed[link]
        assert set(entry) == {"p0_mm", "p1_mm", "radius_mm"}
        assert np.allclose(entry["p0_mm"], p0, atol=0.006)
        assert np.allclose(entry["p1_mm"], p1, atol=0.006)
        assert abs(entry["radius_mm"] - radius) < 0.006


def _inside_cylinder(vertices, p0, p1, radius):
    axis = p1 - p0
    t = (vertices - p0) @ axis / (axis @ axis)
    radial = np.linalg.norm(vertices - p0 - t[:, None] * axis, axis=1)
    return (t >= 0.0) & (t <= 1.0) & (radial <= radius)


@pytest.mark.parametrize("name", sorted(MESH_LINKS))
def test_collision_cylinder_roughly_encloses_the_link_mesh(name):
    with open(COLLISION_YAML, encoding="utf-8") as stream:
        entry = yaml.safe_load(stream)["collision"][MESH_LINKS[name]]
    p0, p1 = np.array(entry["p0_mm"]), np.array(entry["p1_mm"])
    radius = entry["radius_mm"]
    corners = mesh(name)
    centroids = corners.mean(axis=1)
    # Weight by area: the body's big faces, not the many small triangles of the details.
    weight = areas(corners)
    inside = _inside_cylinder(centroids, p0, p1, radius)
    assert weight[inside].sum() >= 0.5 * weight.sum(), "the cylinder misses the main body"
    lo, hi = extent(corners)
    ends = np.stack([p0, p1])
    assert np.all(ends >= lo - radius) and np.all(ends <= hi + radius), \
        "the cylinder's axis stays within the link's extent"

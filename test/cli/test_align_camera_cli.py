"""`rosrun raptor_viz raptor_align_camera`: a views file and a calibration in, a mount file
out (config/camera/NAME.yaml's format, read back by camera/mount.py); exit 2 with one
line on bad input, and never an existing file overwritten without --replace."""
import math
import os
import subprocess

import numpy as np
import pytest
import yaml

from cli import in_process
from raptor_viz.camera import mount, projection
from raptor_viz.cli import align_camera
from raptor_viz.model import joints, kinematics, transforms

TABLE = kinematics.load_dh_table()
K = [900.0, 0.0, 639.5, 0.0, 900.0, 359.5, 0.0, 0.0, 1.0]
D = [-0.12, 0.03, 0.0005, -0.0003, 0.0]
CAMERA = projection.camera_model({"K": K, "D": D, "width": 1280, "height": 720,
                                  "distortion_model": "plumb_bob"})
#: camera_link in base_link: 0.8 m behind and 0.7 m above the base, pitched down.
XYZ, RPY = (-0.4, 0.05, 0.7), (0.02, 0.6, -0.05)


def calibration_text():
    def matrix(rows, cols, data):
        return {"rows": rows, "cols": cols, "data": list(data)}
    return yaml.safe_dump({
        "image_width": 1280, "image_height": 720, "camera_name": "pilot_camera",
        "camera_matrix": matrix(3, 3, K), "distortion_model": "plumb_bob",
        "distortion_coefficients": matrix(1, 5, D),
        "rectification_matrix": matrix(3, 3, np.eye(3).ravel().tolist()),
        "projection_matrix": matrix(3, 4, [K[0], 0, K[2], 0, 0, K[4], K[5], 0, 0, 0, 1, 0])})


def views_document(count=12, noise_px=0.3, seed=0):
    """Views in degrees, joints by name, of poses whose jaw tip is well inside the picture."""
    registry = joints.load()
    low = np.array([registry[n].lower for n in kinematics.ARM_JOINTS], float)
    high = np.array([registry[n].upper for n in kinematics.ARM_JOINTS], float)
    optical = projection.optical_from_link(projection.pose_matrix(XYZ, RPY))
    rng = np.random.default_rng(seed)
    views = []
    while len(views) < count:
        q = rng.uniform(low, high)
        seen = projection.project(kinematics.forward(q, TABLE)[:3, 3], optical, CAMERA)
        u, v = seen.pixels[0]
        if seen.in_image[0] and 20 < u < 1260 and 20 < v < 700:
            pixel = seen.pixels[0] + rng.normal(0, noise_px, 2)
            views.append({"joints": dict(zip(kinematics.ARM_JOINTS,
                                             [float(a) for a in np.degrees(q)])),
                          "pixel": [float(pixel[0]), float(pixel[1])]})
    return {"angles": "deg", "views": views}


@pytest.fixture
def files(tmp_path):
    views = tmp_path / "views.yaml"
    views.write_text(yaml.safe_dump(views_document()))
    calibration = tmp_path / "pilot_camera_calibration.yaml"
    calibration.write_text(calibration_text())
    return tmp_path, str(views), str(calibration)


def align_script(*args, env=None):
    """The installed script, through rosrun."""
    return subprocess.run(["rosrun", "raptor_viz", "raptor_align_camera"] + list(args),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False,
                          env=env)


def align(*args):
    """Its main() in this process (in_process.py says why)."""
    return in_process.run(align_camera.main, args)


def test_writes_a_mount_file_that_mount_reads_back(files):
    folder, views, calibration = files
    output = str(folder / "found.yaml")
    result = align(views, calibration, output)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.decode().splitlines()
    assert lines[0].startswith("raptor_align_camera: 12 views, reprojection error RMS ")
    assert lines[1].startswith("uncertainty for 1 px of click noise: ")
    assert lines[-1] == "wrote %s" % output
    found = mount.read(output)
    assert found.parent == "vehicle"
    assert np.linalg.norm(np.subtract(found.xyz, XYZ)) < 0.003   # 0.3 px clicks
    angle = transforms.rotation_error(transforms.rpy_matrix(found.rpy),
                                      transforms.rpy_matrix(RPY))
    assert math.degrees(angle) < 0.15
    assert "12 views in views.yaml" in found.source
    assert not os.path.exists(output + ".part")


def test_a_link_planted_at_the_old_temporary_name_is_not_followed(files):
    """The mount file used to be written through FILE.part: a link there, or a stale
    .part, must neither be written through nor stop the write."""
    folder, views, calibration = files
    victim = folder / "victim.txt"
    victim.write_text("not yours\n")
    output = folder / "found.yaml"
    os.symlink(str(victim), str(output) + ".part")
    result = align(views, calibration, str(output))
    assert result.returncode == 0, result.stderr
    assert victim.read_text() == "not yours\n"
    assert mount.read(str(output)).parent == "vehicle"
    assert sorted(p.name for p in folder.iterdir() if p.name.endswith(".part")) == \
        ["found.yaml.part"]


def test_json_views_and_another_parent(files):
    folder, _, calibration = files
    views = folder / "views.json"
    import json
    views.write_text(json.dumps(views_document(noise_px=0.0)))
    output = str(folder / "on_rov.yaml")
    result = align(str(views), calibration, output, "--parent", "rov_frame",
                   "--mount-xyz", "0.3 0 -0.2", "--mount-rpy", "0 0 0.1")
    assert result.returncode == 0, result.stderr
    found = mount.read(output)
    expected = (projection.pose_matrix((0.3, 0, -0.2), (0, 0, 0.1))
                @ projection.pose_matrix(XYZ, RPY))
    assert found.parent == "rov_frame"
    assert np.allclose(found.xyz, expected[:3, 3], atol=1e-5)
    assert np.allclose(transforms.rpy_matrix(found.rpy), expected[:3, :3], atol=1e-5)


def test_an_existing_file_is_kept_unless_replace(files):
    folder, views, calibration = files
    output = folder / "mine.yaml"
    output.write_text("my own notes\n")
    result = align(views, calibration, str(output))
    assert result.returncode == 2
    assert result.stderr.decode().count("\n") == 1
    assert "mine.yaml exists: refusing to overwrite it (--replace replaces it)" in \
        result.stderr.decode()
    assert output.read_text() == "my own notes\n"
    result = align(views, calibration, str(output), "--replace")
    assert result.returncode == 0, result.stderr
    assert mount.read(str(output)).parent == "vehicle"


def test_the_output_is_the_same_in_any_locale(files):
    folder, views, calibration = files
    env = dict(os.environ, LC_ALL="de_DE.UTF-8", LANG="de_DE.UTF-8")
    first = align_script(views, calibration, str(folder / "a.yaml"))
    second = align_script(views, calibration, str(folder / "b.yaml"), env=env)
    assert second.returncode == 0, second.stderr
    assert first.stdout.replace(b"a.yaml", b"b.yaml") == second.stdout
    assert (folder / "a.yaml").read_text() == (folder / "b.yaml").read_text()


def write_views(folder, document, name="bad.yaml"):
    path = folder / name
    path.write_text(yaml.safe_dump(document) if not isinstance(document, str) else document)
    return str(path)


def refused(folder, views, calibration, message, *extra):
    output = folder / "out.yaml"
    result = align(views, calibration, str(output), *extra)
    err = result.stderr.decode()
    assert result.returncode == 2, (result.stdout, err)
    assert err.count("\n") == 1 and message in err, err
    assert result.stdout == b""
    assert not output.exists() and not (folder / "out.yaml.part").exists()


def test_too_few_views_are_refused(files):
    folder, _, calibration = files
    views = write_views(folder, views_document(count=5))
    refused(folder, views, calibration, "raptor_align_camera: %s: 5 views; at least 6 are needed"
            % views)


def test_a_pixel_outside_the_picture_is_refused(files):
    folder, _, calibration = files
    document = views_document()
    document["views"][3]["pixel"] = [100.0, 720.0]
    refused(folder, write_views(folder, document), calibration,
            "view 4: pixel (100, 720) is outside the 1280x720 image")


def test_a_duplicate_view_is_refused(files):
    folder, _, calibration = files
    document = views_document()
    document["views"][5] = dict(document["views"][0])
    refused(folder, write_views(folder, document), calibration,
            "views 1 and 6 put the jaw tip 0.0 mm apart")


@pytest.mark.parametrize("text, message", [
    ("angles: deg\nviews: [\n", "is not valid YAML"),
    ("angles: grad\nviews: []\n", "angles must be deg or rad, not 'grad'"),
    ("angles: deg\nviews:\n- joints: {}\n  pixel: [1, 2]\n",
     "views[0].joints has no %s" % kinematics.ARM_JOINTS[0]),
])
def test_a_bad_views_file_is_one_line(files, text, message):
    folder, _, calibration = files
    refused(folder, write_views(folder, text), calibration, message)


def test_a_bad_calibration_is_one_line(files):
    folder, views, _ = files
    broken = folder / "broken_calibration.yaml"
    broken.write_text(calibration_text().replace("distortion_model: plumb_bob",
                                                 "distortion_model: pinhole"))
    refused(folder, views, str(broken), "broken_calibration.yaml: distortion_model")


@pytest.mark.parametrize("extra, message", [
    (("--parent", "rov_frame"), "--parent rov_frame needs --mount-xyz and --mount-rpy"),
    (("--parent", "rov frame"), "--parent 'rov frame' is not a link name"),
    (("--mount-xyz", "0 0 0", "--mount-rpy", "0 0 0"), "coincides with base_link"),
    (("--parent", "rov", "--mount-xyz", "0 0", "--mount-rpy", "0 0 0"), "three numbers"),
    (("--parent", "rov", "--mount-xyz", "0 0 1,5", "--mount-rpy", "0 0 0"),
     "'1,5' is not a number"),
])
def test_bad_options_are_one_line(files, extra, message):
    folder, views, calibration = files
    refused(folder, views, calibration, message, *extra)


def test_a_missing_views_file_is_one_line(files):
    folder, _, calibration = files
    refused(folder, str(folder / "nowhere.yaml"), calibration, "nowhere.yaml: no such file")

"""The camera's mount from clicked jaw tips (camera/alignment.py), on synthetic views: a
known mount, the arm at random poses within its limits whose jaw tip is in the picture,
the jaw tip projected and given Gaussian click noise.

What 1 px of click noise allows is an information limit, not the solver's: solvePnP's
Levenberg-Marquardt refinement minimises the pixel error, the maximum-likelihood estimate
for Gaussian clicks, and its scatter is the Cramer-Rao bound sigma^2 (J^T J)^-1 that
alignment._uncertainty reports. A click of 1 px is Z / f of the jaw tip's distance Z
sideways (2.2 mm at 2 m with f = 900 px), and the camera's distance along its axis is
known only through the points' spread in the picture, a few times worse. So the issue's
2 mm / 0.2 deg is met at 12 views with the camera about 1 m from the jaws, not from the
example mount's 2 m (pilot_camera.yaml, the operator's rviz view), where 12 views give 3 mm
(median) and 24 views 2 mm. Measured over seeds 0-99 (numbers in the tests below).
"""
import math

import numpy as np
import pytest

from raptor_viz.camera import alignment, mount, projection
from raptor_viz.model import data_files, joints, kinematics, transforms
from raptor_viz.model.data_errors import DataFileError

TABLE = kinematics.load_dh_table()
THRESHOLDS = alignment.load_thresholds()
#: An HD pilot camera: 1280 x 720 px, f = 900 px (70.8 deg across), a mild barrel lens.
CAMERA = projection.camera_model({
    "K": [900.0, 0.0, 639.5, 0.0, 900.0, 359.5, 0.0, 0.0, 1.0],
    "D": [-0.12, 0.03, 0.0005, -0.0003, 0.0], "width": 1280, "height": 720,
    "distortion_model": "plumb_bob"})
#: camera_link 0.8 m behind and 0.7 m above the base, pitched 0.6 rad down: the jaws
#: 0.8-1.6 m away.
NEAR = projection.pose_matrix((-0.4, 0.05, 0.7), (0.02, 0.6, -0.05))
#: The example mount (config/camera/pilot_camera.yaml): the jaws 1.5-2.5 m away.
EXAMPLE = mount.read("pilot_camera")
OPERATOR = projection.pose_matrix(EXAMPLE.xyz, EXAMPLE.rpy)
SEEDS = range(100)


def limits():
    registry = joints.load()
    low = [registry[name].lower for name in kinematics.ARM_JOINTS]
    high = [registry[name].upper for name in kinematics.ARM_JOINTS]
    return np.array(low, dtype=float), np.array(high, dtype=float)


def synthetic_views(link_in_base, rng, count=12, noise_px=1.0, margin_px=20):
    """Views of random poses within the limits whose jaw tip is in the picture (not
    within margin_px of its edge, where a click would be refused after noise)."""
    optical = projection.optical_from_link(link_in_base)
    low, high = limits()
    views = []
    while len(views) < count:
        q = rng.uniform(low, high)
        tip = kinematics.forward(q, TABLE)[:3, 3]
        seen = projection.project(tip, optical, CAMERA)
        u, v = seen.pixels[0]
        if not (seen.in_image[0] and margin_px < u < CAMERA.width - margin_px
                and margin_px < v < CAMERA.height - margin_px):
            continue
        views.append(alignment.View(tuple(q), tuple(seen.pixels[0] + rng.normal(0, noise_px, 2))))
    return views


def errors(result, link_in_base):
    """(position error mm, rotation error deg) of the found camera_link."""
    found = result.link_in_parent
    return (1000.0 * np.linalg.norm(found[:3, 3] - link_in_base[:3, 3]),
            math.degrees(transforms.rotation_error(found[:3, :3], link_in_base[:3, :3])))


def scatter(link_in_base, count):
    found = []
    for seed in SEEDS:
        result = alignment.align(synthetic_views(link_in_base, np.random.default_rng(seed),
                                                 count), CAMERA, TABLE, THRESHOLDS)
        found.append(errors(result, link_in_base) + (result.sigma_mm, result.sigma_deg,
                                                     result.rms_px))
    return np.array(found)


def test_exact_clicks_give_the_mount_exactly():
    views = synthetic_views(NEAR, np.random.default_rng(1), noise_px=0.0)
    result = alignment.align(views, CAMERA, TABLE, THRESHOLDS)
    position_mm, rotation_deg = errors(result, NEAR)
    assert position_mm < 1e-6 and rotation_deg < 1e-7
    assert result.max_px < 1e-6
    assert np.allclose(result.optical_in_base, projection.optical_from_link(NEAR), atol=1e-9)


def test_a_fisheye_lens_is_solved_through_its_own_model():
    """solvePnP knows no equidistant lens: the clicks are undistorted first, and the
    residuals are in the picture's own (distorted) pixels."""
    fisheye = projection.camera_model({
        "K": [500.0, 0.0, 639.5, 0.0, 500.0, 359.5, 0.0, 0.0, 1.0],
        "D": [0.08, -0.02, 0.004, -0.001], "width": 1280, "height": 720,
        "distortion_model": "equidistant"})
    optical = projection.optical_from_link(NEAR)
    rng = np.random.default_rng(10)
    low, high = limits()
    views = []
    while len(views) < 12:
        q = rng.uniform(low, high)
        seen = projection.project(kinematics.forward(q, TABLE)[:3, 3], optical, fisheye)
        if seen.in_image[0]:
            views.append(alignment.View(tuple(q), tuple(seen.pixels[0])))
    result = alignment.align(views, fisheye, TABLE, THRESHOLDS)
    position_mm, rotation_deg = errors(result, NEAR)
    assert position_mm < 1e-3 and rotation_deg < 1e-4 and result.max_px < 1e-3


def test_another_parent_gets_the_mount_in_that_parent():
    """base_link 0.3 m ahead of and 0.2 m below rov_frame, turned 0.1 rad: the mount in
    rov_frame is base_link's pose there times the camera's in base_link."""
    base_in_rov = projection.pose_matrix((0.3, 0.0, -0.2), (0.0, 0.0, 0.1))
    views = synthetic_views(NEAR, np.random.default_rng(2), noise_px=0.0)
    result = alignment.align(views, CAMERA, TABLE, THRESHOLDS, base_in_parent=base_in_rov)
    assert np.allclose(result.link_in_parent, base_in_rov @ NEAR, atol=1e-9)


def test_1px_clicks_1m_away_meet_2mm_and_0_2deg():
    """Camera ~1 m from the jaws, 12 views, 1 px: measured median 1.79 mm / 0.086 deg,
    worst of 100 seeds 6.39 mm / 0.284 deg (the tail of a 3-D Gaussian stretched along
    the camera's axis: the worst of 100 is 3-4 times the median). 24 views: median
    1.06 mm / 0.055 deg, worst 2.84 mm / 0.125 deg."""
    found = scatter(NEAR, 12)
    position, rotation = found[:, 0], found[:, 1]
    assert np.median(position) <= 2.0 and np.median(rotation) <= 0.2
    assert position.max() <= 7.0 and rotation.max() <= 0.3


def test_from_the_example_mount_2m_away_the_reported_uncertainty_is_honest():
    """2 m from the jaws the same clicks give median 3.28 mm / 0.113 deg, worst 8.89 mm /
    0.267 deg: not the issue's 2 mm (see the module's text), and the command says so: the
    uncertainty it prints matches the scatter (error / sigma about 0.8 in the median,
    as for a 3-D Gaussian's norm over its RMS), and the residual is the noise's."""
    found = scatter(OPERATOR, 12)
    position, rotation, sigma_mm, sigma_deg, rms = found.T
    assert 2.5 <= np.median(position) <= 4.0
    assert 0.6 <= np.median(position / sigma_mm) <= 1.0
    assert 0.6 <= np.median(rotation / sigma_deg) <= 1.0
    # 24 residuals of 1 px per axis minus 6 fitted unknowns: sqrt(2 * 18 / 24) = 1.22 px
    assert np.median(rms) == pytest.approx(math.sqrt(2 * 18 / 24.0), abs=0.12)


def test_more_views_from_2m_reach_2mm_in_the_median():
    """24 views from 2 m: measured median 2.12 mm / 0.073 deg, worst 6.26 mm / 0.203 deg."""
    found = scatter(OPERATOR, 24)
    assert np.median(found[:, 0]) <= 2.2 and np.median(found[:, 1]) <= 0.1


def test_a_bad_click_shows_as_the_worst_view():
    views = synthetic_views(NEAR, np.random.default_rng(3), noise_px=0.5)
    u, v = views[4].pixel
    views[4] = views[4]._replace(pixel=(u + 25.0, v))
    result = alignment.align(views, CAMERA, TABLE, THRESHOLDS)
    assert result.worst_view == 4 and result.max_px > 10


def refusal(views, camera=CAMERA):
    with pytest.raises(alignment.AlignmentError) as caught:
        alignment.align(views, camera, TABLE, THRESHOLDS)
    return str(caught.value)


def test_too_few_views_are_refused():
    views = synthetic_views(NEAR, np.random.default_rng(4), count=5)
    assert refusal(views).startswith("5 views; at least 6 are needed")


def test_a_pixel_outside_the_image_is_refused():
    views = synthetic_views(NEAR, np.random.default_rng(5))
    views[2] = views[2]._replace(pixel=(1280.0, 100.0))
    assert refusal(views) == "view 3: pixel (1280, 100) is outside the 1280x720 image"


def test_the_same_jaw_tip_twice_is_refused():
    """Turning the wrist about its own axis leaves the jaw tip where it is."""
    views = synthetic_views(NEAR, np.random.default_rng(6))
    q = list(views[0].joints)
    q[5] += 1.0
    views[7] = alignment.View(tuple(q), views[0].pixel)
    assert refusal(views).startswith("views 1 and 8 put the jaw tip 0.0 mm apart")


def test_jaw_tips_on_one_line_are_refused():
    views = synthetic_views(NEAR, np.random.default_rng(7))
    line = np.outer(np.linspace(0, 1, len(views)), [0.4, 0.3, 0.1]) + [0.5, 0.0, 0.2]
    line[:, 1] += 0.01 * np.sin(np.arange(len(views)))      # 1 cm off the line
    with pytest.raises(alignment.AlignmentError, match="nearly on one line .spread ratio"):
        alignment.check_views(views, line, CAMERA, THRESHOLDS)


def test_jaw_tips_in_a_plane_through_the_lens_are_refused():
    """The arm only straight ahead of a camera above it (azimuth 0, no wrist yaw): every
    jaw tip is in the vertical plane through the lens, and on one line in the picture."""
    ahead = projection.pose_matrix((-0.4, 0.0, 0.7), (0.0, 0.6, 0.0))
    optical = projection.optical_from_link(ahead)
    rng = np.random.default_rng(8)
    low, high = limits()
    views = []
    while len(views) < 12:
        q = rng.uniform(low, high)
        q[0] = q[4] = 0.0
        seen = projection.project(kinematics.forward(q, TABLE)[:3, 3], optical, CAMERA)
        if seen.in_image[0]:
            views.append(alignment.View(tuple(q), tuple(seen.pixels[0])))
    assert "the clicked pixels lie nearly on one line in the picture" in refusal(views)


def test_views_too_close_together_are_refused_as_too_weak():
    """Jaw tips within about 10 cm of each other, 2 m from the lens: round enough and not
    on a line, but 1 px of noise would move the camera by centimetres."""
    optical = projection.optical_from_link(OPERATOR)
    rng = np.random.default_rng(9)
    low, high = limits()
    centre = np.array([0.1, -0.5, 0.9, 0.3, 0.2, 0.0])
    views = []
    while len(views) < 8:
        q = centre + rng.uniform(-0.1, 0.1, 6)
        tip = kinematics.forward(np.clip(q, low, high), TABLE)[:3, 3]
        seen = projection.project(tip, optical, CAMERA)
        if seen.in_image[0] and all(np.linalg.norm(np.subtract(
                alignment.jaw_tips([v], TABLE)[0], tip)) > 0.02 for v in views):
            views.append(alignment.View(tuple(np.clip(q, low, high)), tuple(seen.pixels[0])))
    message = refusal(views)
    assert message.startswith("the views fix the camera too weakly: 1 px of click noise "
                              "gives "), message


def test_the_spread_ratio_measures_lines_and_clouds():
    assert alignment.spread_ratio([[0, 0, 0], [1, 1, 1], [2, 2, 2]]) < 1e-12
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    assert alignment.spread_ratio(cube) == pytest.approx(1.0)


def views_document(**change):
    document = {"angles": "deg", "views": [
        {"joints": {name: 10.0 * i for i, name in enumerate(kinematics.ARM_JOINTS)},
         "pixel": [100, 200.5]}]}
    document.update(change)
    return document


def test_a_views_file_in_degrees_is_read_in_radians():
    views = alignment.parse_views(views_document(), kinematics.ARM_JOINTS, "v.yaml")
    assert np.allclose(views[0].joints, np.radians([0, 10, 20, 30, 40, 50]))
    assert views[0].pixel == (100.0, 200.5)
    radians = alignment.parse_views(views_document(angles="rad"), kinematics.ARM_JOINTS, "v")
    assert np.allclose(radians[0].joints, [0, 10, 20, 30, 40, 50])


def one_view(**change):
    view = dict(views_document()["views"][0], **change)
    return views_document(views=[view])


ARM = kinematics.ARM_JOINTS
JAW = [name for name in joints.load().names if name not in ARM][0]


@pytest.mark.parametrize("document, message", [
    ([], "v.yaml: must be a mapping with angles and views"),
    (views_document(angles="degrees"), "v.yaml: angles must be deg or rad, not 'degrees'"),
    (views_document(units="deg"), "v.yaml: units is not a key of a views file"),
    (views_document(views={}), "v.yaml: views must be a list of views"),
    (one_view(pixel=[1]), "v.yaml: views[0].pixel must be [u, v], two finite numbers"),
    (one_view(pixel=["1", 2]), "v.yaml: views[0].pixel must be [u, v]"),
    (one_view(joints={n: 0.0 for n in ARM[1:]}), "v.yaml: views[0].joints has no %s" % ARM[0]),
    (one_view(joints=dict({n: 0.0 for n in ARM}, **{JAW: 0.05})),
     "v.yaml: views[0].joints.%s is not an arm joint" % JAW),
    (one_view(joints=dict({n: 0.0 for n in ARM}, **{ARM[2]: float("nan")})),
     "v.yaml: views[0].joints.%s must be a finite number, not nan" % ARM[2]),
    (one_view(joints=dict({n: 0.0 for n in ARM}, **{ARM[2]: True})),
     "v.yaml: views[0].joints.%s must be a finite number, not True" % ARM[2]),
    (views_document(views=[{"joints": {}}]), "v.yaml: views[0] must have joints and pixel"),
])
def test_a_bad_views_file_is_one_line_naming_the_key(document, message):
    with pytest.raises(DataFileError) as caught:
        alignment.parse_views(document, ARM, "v.yaml")
    assert str(caught.value).startswith(message)
    assert "\n" not in str(caught.value)


def test_the_thresholds_are_checked(tmp_path):
    path = tmp_path / "camera_alignment.yaml"
    good = data_files.read_yaml(data_files.config_path(alignment.THRESHOLDS_FILE))
    good["camera_alignment"]["min_views"] = 3
    import yaml
    path.write_text(yaml.safe_dump(good))
    with pytest.raises(DataFileError, match="camera_alignment.min_views must be at least 4"):
        alignment.load_thresholds(str(path))

"""The camera model and the projection of the arm into the picture (camera/projection.py):
checked against a pinhole worked by hand, and against OpenCV's inverse (undistortPoints)."""
import math

import cv2
import numpy as np
import pytest

from raptor_viz.camera import calibration, mount, projection
from raptor_viz.model import data_files, kinematics, transforms

INFO = {"K": [800.0, 0.0, 320.0, 0.0, 780.0, 240.0, 0.0, 0.0, 1.0],
        "D": [-0.2, 0.05, 0.001, -0.002, 0.0], "width": 640, "height": 480,
        "distortion_model": "plumb_bob"}


def camera(**change):
    return projection.camera_model(dict(INFO, **change))


def looking_forward():
    """camera_optical_frame of a camera_link at the origin of F, looking along F's +x."""
    return projection.optical_from_link(np.eye(4))


def test_a_pinhole_puts_a_point_where_similar_triangles_do():
    pinhole = camera(D=[0.0] * 5)
    # 2 m ahead, 0.1 m left, 0.05 m up: left is -u (image x is right), up is -v.
    result = projection.project([[2.0, 0.1, 0.05]], looking_forward(), pinhole)
    assert result.in_front[0] and result.in_image[0]
    assert np.allclose(result.pixels[0], [320 - 800 * 0.1 / 2.0, 240 - 780 * 0.05 / 2.0])


def test_distortion_is_opencvs_and_undistorts_back():
    lens = camera()
    points = np.array([[2.0, 0.5, 0.3], [1.5, -0.4, -0.2], [3.0, 0.0, 0.0]])
    result = projection.project(points, looking_forward(), lens)
    ideal = cv2.undistortPoints(result.pixels.reshape(-1, 1, 2), lens.K, lens.D).reshape(-1, 2)
    # the optical frame: x right = -y of F, y down = -z of F, depth = x of F
    expected = np.stack([-points[:, 1] / points[:, 0], -points[:, 2] / points[:, 0]], axis=1)
    assert np.allclose(ideal, expected, atol=1e-6)
    pinhole = projection.project(points, looking_forward(), camera(D=[0.0] * 5)).pixels
    assert np.linalg.norm(result.pixels[0] - pinhole[0]) > 2   # the lens does bend them


def test_points_behind_the_camera_are_not_visible():
    result = projection.project([[-2.0, 0.1, 0.0], [0.0, 0.3, 0.0], [2.0, 0.0, 0.0]],
                                looking_forward(), camera())
    assert list(result.in_front) == [False, False, True]
    assert list(result.in_image) == [False, False, True]
    assert np.all(np.isnan(result.pixels[:2]))


def test_a_point_in_front_but_outside_the_picture_is_not_in_it():
    # 80 deg to the side: in front, but the distortion polynomial would fold it back in.
    side = [math.cos(math.radians(80)), math.sin(math.radians(80)), 0.0]
    result = projection.project([side, [2.0, 2.0, 0.0]], looking_forward(), camera())
    assert list(result.in_front) == [True, True]
    assert list(result.in_image) == [False, False]


def test_the_optical_frame_is_rep103s():
    # z forward (camera_link x), x right (camera_link -y), y down (camera_link -z)
    optical = projection.OPTICAL_IN_LINK[:3, :3]
    assert np.allclose(optical[:, 2], [1, 0, 0])
    assert np.allclose(optical[:, 0], [0, -1, 0])
    assert np.allclose(optical[:, 1], [0, 0, -1])
    assert np.allclose(optical, transforms.rpy_matrix(mount.OPTICAL_RPY))


def test_the_mount_moves_the_camera():
    """A camera_link 1 m behind F's origin, pitched 0.3 rad down, sees F's origin 0.3 rad
    above its axis: above the centre, v = cy - fy tan(0.3)."""
    pinhole = camera(D=[0.0] * 5)
    link = projection.pose_matrix((-1.0, 0.0, 0.0), (0.0, 0.3, 0.0))
    result = projection.project([[0.0, 0.0, 0.0]], projection.optical_from_link(link), pinhole)
    assert np.allclose(result.pixels[0], [320.0, 240.0 - 780.0 * math.tan(0.3)])


@pytest.mark.parametrize("rpy", [(0.1, -0.4, 2.0), (-3.0, 1.2, -0.7), (0.0, 0.0, 0.0),
                                 (2.5, -1.5, 0.3)])
def test_rpy_from_matrix_inverts_urdfs_rpy(rpy):
    back = projection.rpy_from_matrix(transforms.rpy_matrix(rpy))
    assert np.allclose(transforms.rpy_matrix(back), transforms.rpy_matrix(rpy), atol=1e-12)
    assert np.allclose(back, rpy, atol=1e-12)


def test_the_arm_points_end_at_tool0():
    table = kinematics.load_dh_table()
    q = np.array([0.3, -0.8, 1.1, 0.2, -0.4, 0.9])
    points = projection.arm_points(q, table)
    assert points.shape == (7, 3)
    assert np.allclose(points[0], 0.0)
    assert np.allclose(points[-1], kinematics.forward(q, table)[:3, 3])


@pytest.mark.parametrize("change, words", [
    ({"K": [0.0] * 9}, "no camera matrix"),
    ({"K": [1.0] * 8}, "9 finite numbers"),
    ({"D": [0.0] * 4}, "5 finite numbers for plumb_bob"),
    ({"D": [float("nan")] * 5}, "5 finite numbers"),
    ({"distortion_model": "pinhole"}, "'pinhole' is not one of"),
    ({"width": 0}, "width and height"),
])
def test_an_unusable_camera_info_is_refused_naming_the_field(change, words):
    with pytest.raises(projection.CameraModelError, match=words):
        camera(**change)


def test_a_calibration_file_is_a_camera_model():
    path = data_files.config_path("synthetic_camera_calibration.yaml", model="camera")
    model = projection.camera_model(calibration.read(path))
    assert (model.width, model.height) == (320, 240)
    assert model.K[0, 0] == pytest.approx(248.4189)


def test_a_fisheye_projects_with_opencvs_fisheye_model():
    lens = camera(distortion_model="equidistant", D=[0.05, -0.01, 0.0, 0.0])
    point = np.array([[2.0, 0.4, -0.3]])
    pixel = projection.project(point, looking_forward(), lens).pixels
    back = cv2.fisheye.undistortPoints(pixel.reshape(-1, 1, 2), lens.K,
                                       lens.D.reshape(4, 1)).reshape(2)
    assert np.allclose(back, [-0.4 / 2.0, 0.3 / 2.0], atol=1e-6)

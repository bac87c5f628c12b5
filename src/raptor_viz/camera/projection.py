"""Points of the arm -> pixels of the pilot camera (OpenCV's pinhole model with distortion).

Pure: numpy and OpenCV, no sensor_msgs. The camera model comes from anything shaped like
a sensor_msgs/CameraInfo (attributes or keys K, D, width, height, distortion_model; ROS 2's
lowercase k, d too), which calibration.Calibration (a calibration file, read) also is, so
that the console, the alignment command and the tests all project the same way.

Frames (REP-103): camera_link is x forward, y left, z up; camera_optical_frame is z
forward, x right, y down, camera_link * rpy(-pi/2, 0, -pi/2) (mount.OPTICAL_RPY). The
mount file gives camera_link in its parent link (xyz m, rpy rad); a point is projected
from the frame it is given in with the pose of camera_optical_frame in that frame.
"""
import collections
import math

import cv2
import numpy as np

from raptor_viz.camera import calibration, mount
from raptor_viz.model import kinematics, transforms

#: Distortion models and their coefficient counts (calibration.py's): plumb_bob and
#: rational_polynomial through cv2.projectPoints, equidistant through cv2.fisheye.
DISTORTION_COEFFICIENTS = calibration.DISTORTION_COEFFICIENTS
#: camera_optical_frame in camera_link (REP-103): rpy(-pi/2, 0, -pi/2).
OPTICAL_IN_LINK = np.eye(4)
OPTICAL_IN_LINK[:3, :3] = transforms.rpy_matrix(mount.OPTICAL_RPY)
#: Points closer than this in front of the lens (m) count as behind it: a pinhole divides
#: by depth, so a point at the lens has no pixel, and one just in front of it an absurd one.
MIN_DEPTH_M = 1e-3


class CameraModelError(ValueError):
    """A camera model that cannot project: the text names the field."""


CameraModel = collections.namedtuple("CameraModel", "K D width height distortion_model")
CameraModel.__doc__ = """K: 3x3 intrinsic matrix (px); D: distortion coefficients (ROS's
order, OpenCV's); width, height: image size (px); distortion_model: ROS's name."""

Projection = collections.namedtuple("Projection", "pixels in_front in_image")
Projection.__doc__ = """pixels: (N, 2) u, v (px; OpenCV's convention: the top-left
pixel's centre is (0, 0)), NaN for points behind the camera; in_front: (N,) bool, depth >
MIN_DEPTH_M; in_image: (N,) bool, in front and inside the image."""


def _field(info, *names):
    for name in names:
        if isinstance(info, dict):
            if name in info:
                return info[name]
        elif hasattr(info, name):
            return getattr(info, name)
    raise CameraModelError("camera info has no %s" % names[0])


def camera_model(info):
    """A CameraModel from a CameraInfo-like object or dict; CameraModelError if unusable."""
    k = np.asarray(_field(info, "K", "k"), dtype=float).reshape(-1)
    if k.size != 9 or not np.all(np.isfinite(k)):
        raise CameraModelError("camera info K must be 9 finite numbers, not %r" % (list(k),))
    k = k.reshape(3, 3)
    if not (k[0, 0] > 0 and k[1, 1] > 0 and k[2, 2] == 1.0 and k[1, 0] == k[2, 0] == k[2, 1] == 0):
        raise CameraModelError("camera info K is no camera matrix (fx, fy > 0, last row "
                               "0 0 1): %r (an uncalibrated camera has K all zero)"
                               % (k.tolist(),))
    model = str(_field(info, "distortion_model"))
    d = np.asarray(_field(info, "D", "d"), dtype=float).reshape(-1)
    if model not in DISTORTION_COEFFICIENTS:
        raise CameraModelError("camera info distortion_model %r is not one of %s"
                               % (model, ", ".join(sorted(DISTORTION_COEFFICIENTS))))
    if d.size != DISTORTION_COEFFICIENTS[model] or not np.all(np.isfinite(d)):
        raise CameraModelError("camera info D must be %d finite numbers for %s, not %r"
                               % (DISTORTION_COEFFICIENTS[model], model, list(d)))
    width, height = int(_field(info, "width")), int(_field(info, "height"))
    if width <= 0 or height <= 0:
        raise CameraModelError("camera info width and height must be > 0, not %dx%d"
                               % (width, height))
    return CameraModel(k, d, width, height, model)


def pose_matrix(xyz, rpy):
    """4x4 of a URDF origin: translation xyz (m), fixed-axis roll pitch yaw (rad)."""
    matrix = np.eye(4)
    matrix[:3, :3] = transforms.rpy_matrix(rpy)
    matrix[:3, 3] = xyz
    return matrix


def rpy_from_matrix(rotation):
    """URDF roll, pitch, yaw (rad) of a rotation matrix: the inverse of
    transforms.rpy_matrix (pitch in [-pi/2, pi/2]; at gimbal lock roll takes it all)."""
    r = np.asarray(rotation, dtype=float)
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    if math.hypot(r[0, 0], r[1, 0]) < 1e-9:
        return (math.atan2(-r[1, 2], r[1, 1]), pitch, 0.0)
    return (math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0]))


def optical_from_link(link_pose):
    """camera_optical_frame's pose from camera_link's (both 4x4 in the same frame)."""
    return np.asarray(link_pose, dtype=float) @ OPTICAL_IN_LINK


def link_from_optical(optical_pose):
    return np.asarray(optical_pose, dtype=float) @ np.linalg.inv(OPTICAL_IN_LINK)


def distorted_pixels(in_camera, camera):
    """Pixels of points (N, 3) in camera_optical_frame, all in front of the lens."""
    objects = np.asarray(in_camera, dtype=float).reshape(-1, 1, 3)
    if camera.distortion_model == "equidistant":
        projected, _ = cv2.fisheye.projectPoints(objects, np.zeros((3, 1)), np.zeros((3, 1)),
                                                 camera.K, camera.D.reshape(4, 1))
    else:
        projected, _ = cv2.projectPoints(objects, np.zeros(3), np.zeros(3), camera.K,
                                         camera.D)
    return projected.reshape(-1, 2)


def project(points, optical_pose, camera):
    """Pixels of points (N, 3) given in frame F, with camera_optical_frame's pose in F
    (4x4) and a CameraModel. Points behind the camera are not projected (NaN, in_front
    False): OpenCV would give them a pixel, mirrored through the centre."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    world_to_camera = np.linalg.inv(np.asarray(optical_pose, dtype=float))
    in_camera = points @ world_to_camera[:3, :3].T + world_to_camera[:3, 3]
    in_front = in_camera[:, 2] > MIN_DEPTH_M
    pixels = np.full((len(points), 2), np.nan)
    if np.any(in_front):
        pixels[in_front] = distorted_pixels(in_camera[in_front], camera)
    # A lens's distortion polynomial folds back far outside its field of view, so a point
    # in front is in the image only when its undistorted direction is too.
    normalised = np.full((len(points), 2), np.nan)
    normalised[in_front] = in_camera[in_front, :2] / in_camera[in_front, 2:3]
    ideal = normalised @ camera.K[:2, :2].T + camera.K[:2, 2]
    margin = 0.5   # px: pixel (0, 0) covers -0.5 .. 0.5
    with np.errstate(invalid="ignore"):
        inside = ((pixels[:, 0] >= -margin) & (pixels[:, 0] < camera.width - margin)
                  & (pixels[:, 1] >= -margin) & (pixels[:, 1] < camera.height - margin))
        sane = ((ideal[:, 0] > -camera.width) & (ideal[:, 0] < 2 * camera.width)
                & (ideal[:, 1] > -camera.height) & (ideal[:, 1] < 2 * camera.height))
    return Projection(pixels, in_front, in_front & inside & sane)


def arm_points(q, table):
    """The arm as points in base_link for one joint vector (rad): the origins of D-H
    frames 0..6 (base_link .. tool0, on the joints' axes; model/kinematics.py), (7, 3)."""
    return kinematics.forward_frames(np.asarray(q, dtype=float), table)[:, :3, 3]

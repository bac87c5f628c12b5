"""The camera's mount from views of the jaw tip: solvePnP on tool0's FK positions.

Each view is one arm pose (six joint angles) and the pixel where the operator clicked the
jaw tip in that picture. The jaw tip is tool0 (docs/model.md: tool0 is the jaw tip on the
wrist-rotate axis), so its position in base_link comes from the D-H model with no offset.
OpenCV's solvePnP gives the pose of base_link in camera_optical_frame: EPnP (and SQPnP
where OpenCV has it, 4.5.3+) for a start, refined by the iterative Levenberg-Marquardt
solver (SOLVEPNP_ITERATIVE with the start as guess), which minimises the reprojection
error in pixels. The result is camera_link's pose in the mount's parent (mount file).

Views are checked before anything is solved (AlignmentError, one line): too few, a pixel
outside the image, two views of the same point, points on a line (in space or in the
picture); and after: a pose that 1 px of click noise would move by more than
max_uncertainty_mm or max_uncertainty_deg (views too weak, whatever their shape). The
thresholds are config/raptor/camera_alignment.yaml's.
"""
import collections
import math

import cv2
import numpy as np

from raptor_viz.camera import projection
from raptor_viz.model import data_files, kinematics, schema, validation
from raptor_viz.model.data_errors import DataFileError

THRESHOLDS_FILE = "camera_alignment.yaml"
#: The thresholds' schema: model/validation.py's, with every other data file's.
THRESHOLDS_SCHEMA = validation.CAMERA_ALIGNMENT

View = collections.namedtuple("View", "joints pixel")
View.__doc__ = "joints: the six arm angles (rad, ARM_JOINTS' order); pixel: (u, v) px."

Alignment = collections.namedtuple(
    "Alignment", "optical_in_base link_in_parent residuals rms_px max_px worst_view "
                 "sigma_mm sigma_deg points")
Alignment.__doc__ = """optical_in_base: camera_optical_frame in base_link (4x4);
link_in_parent: camera_link in the mount's parent (4x4); residuals: (N,) reprojection
error of each view (px); rms_px, max_px; worst_view: index of the largest; sigma_mm,
sigma_deg: the camera position's and rotation's standard deviation that 1 px of click
noise gives with these views (first-order propagation through the solver's Jacobian);
points: the jaw tips in base_link (N, 3)."""


class AlignmentError(ValueError):
    """Views that cannot give a trustworthy mount: the text says why, in one line."""


def load_thresholds(path=None):
    """config/raptor/camera_alignment.yaml (or path), checked; DataFileError if bad."""
    path = data_files.config_path(THRESHOLDS_FILE) if path is None else path
    where = data_files.shown_path(path)
    document = data_files.read_yaml(path, where)
    THRESHOLDS_SCHEMA.check(document, [], schema.Context(where))
    return document["camera_alignment"]


def jaw_tips(views, table):
    """tool0 (the jaw tip) in base_link for each view, (N, 3)."""
    q = np.array([view.joints for view in views], dtype=float).reshape(-1, 6)
    return kinematics.forward(q, table)[:, :3, 3]


def spread_ratio(points):
    """s2 / s1 of the centred points' singular values: 0 on a line, 1 for a round cloud."""
    centred = np.asarray(points, dtype=float) - np.mean(points, axis=0)
    values = np.linalg.svd(centred, compute_uv=False)
    return float(values[1] / values[0]) if values[0] > 0 else 0.0


def check_views(views, points, camera, thresholds):
    """Refuses views that cannot be solved well (AlignmentError). Views are numbered
    from 1 in the messages, as in the file."""
    count = len(views)
    if count < thresholds["min_views"]:
        raise AlignmentError("%d views; at least %d are needed (config/raptor/%s min_views)"
                             % (count, thresholds["min_views"], THRESHOLDS_FILE))
    for number, view in enumerate(views, start=1):
        u, v = view.pixel
        if not (0 <= u <= camera.width - 1 and 0 <= v <= camera.height - 1):
            raise AlignmentError("view %d: pixel (%g, %g) is outside the %dx%d image"
                                 % (number, u, v, camera.width, camera.height))
    limit_m = thresholds["min_distinct_mm"] / 1000.0
    for i in range(count):
        gaps = np.linalg.norm(points[i + 1:] - points[i], axis=1)
        close = np.flatnonzero(gaps < limit_m)
        if close.size:
            j = i + 1 + int(close[0])
            raise AlignmentError(
                "views %d and %d put the jaw tip %.1f mm apart (< %g mm, min_distinct_mm): "
                "the same view twice; move the arm elsewhere" % (i + 1, j + 1,
                                                                 1000 * gaps[close[0]],
                                                                 thresholds["min_distinct_mm"]))
    ratio = spread_ratio(points)
    if ratio < thresholds["min_spread_ratio"]:
        raise AlignmentError("the jaw tips lie nearly on one line (spread ratio %.3f < %g, "
                             "min_spread_ratio): move the arm across, not only along it"
                             % (ratio, thresholds["min_spread_ratio"]))
    pixel_ratio = spread_ratio(np.array([view.pixel for view in views], dtype=float))
    if pixel_ratio < thresholds["min_image_spread_ratio"]:
        raise AlignmentError("the clicked pixels lie nearly on one line in the picture "
                             "(spread ratio %.3f < %g, min_image_spread_ratio): the points "
                             "are in a plane through the lens; move the jaws up and down in "
                             "the picture too" % (pixel_ratio,
                                                  thresholds["min_image_spread_ratio"]))


def _refine(points, pixels, camera, rvec, tvec):
    ok, rvec, tvec = cv2.solvePnP(points, pixels, camera.K, camera.D, rvec.copy(), tvec.copy(),
                                  useExtrinsicGuess=True, flags=cv2.SOLVEPNP_ITERATIVE)
    if not ok:
        return None
    projected, _ = cv2.projectPoints(points, rvec, tvec, camera.K, camera.D)
    residuals = np.linalg.norm(projected.reshape(-1, 2) - pixels, axis=1)
    return rvec, tvec, residuals


def _starts(points, pixels, camera):
    """Initial poses: EPnP, and SQPnP where this OpenCV has it (it is global, and good
    for near-planar points where EPnP is weak)."""
    flags = [cv2.SOLVEPNP_EPNP] + ([cv2.SOLVEPNP_SQPNP] if hasattr(cv2, "SOLVEPNP_SQPNP")
                                   else [])
    for flag in flags:
        try:
            ok, rvec, tvec = cv2.solvePnP(points, pixels, camera.K, camera.D, flags=flag)
        except cv2.error:
            continue
        if ok and np.all(np.isfinite(rvec)) and np.all(np.isfinite(tvec)):
            yield rvec.reshape(3, 1), tvec.reshape(3, 1)


def _pose(rvec, tvec):
    """camera_optical_frame in base_link from solvePnP's base-in-camera rvec, tvec."""
    base_in_camera = np.eye(4)
    base_in_camera[:3, :3] = cv2.Rodrigues(np.asarray(rvec, dtype=float))[0]
    base_in_camera[:3, 3] = np.asarray(tvec, dtype=float).reshape(3)
    return np.linalg.inv(base_in_camera)


def _uncertainty(points, camera, rvec, tvec, pixel_sigma=1.0):
    """What pixel_sigma px of click noise makes of the camera's position (mm) and rotation
    (deg): the root of the trace of the solver's Gauss-Newton covariance sigma^2
    (J^T J)^-1 of (rvec, tvec), carried to the camera pose in base_link by finite
    differences; i.e. the RMS of the 3-D position error and of the rotation angle."""
    _, jacobian = cv2.projectPoints(points, rvec, tvec, camera.K, camera.D)
    j = jacobian[:, :6]
    information = j.T @ j
    if np.linalg.cond(information) > 1e12:
        return math.inf, math.inf
    covariance = pixel_sigma ** 2 * np.linalg.inv(information)
    base = _pose(rvec, tvec)
    params = np.concatenate([np.ravel(rvec), np.ravel(tvec)])
    step = 1e-7
    change = np.zeros((6, 6))   # rows: position (3), rotation vector (3), in base_link
    for k in range(6):
        moved = params.copy()
        moved[k] += step
        pose = _pose(moved[:3], moved[3:])
        change[:3, k] = (pose[:3, 3] - base[:3, 3]) / step
        turn = pose[:3, :3] @ base[:3, :3].T    # a small rotation: its axis * angle is
        delta = 0.5 * np.array([turn[2, 1] - turn[1, 2], turn[0, 2] - turn[2, 0],
                                turn[1, 0] - turn[0, 1]])   # the skew part (Rodrigues
        change[3:, k] = delta / step                        # rounds tiny angles to 0)
    carried = change @ covariance @ change.T
    return (1000.0 * math.sqrt(max(np.trace(carried[:3, :3]), 0.0)),
            math.degrees(math.sqrt(max(np.trace(carried[3:, 3:]), 0.0))))


def _pinhole_problem(pixels, camera):
    """(pixels, camera) for cv2.solvePnP, which knows no fisheye: an equidistant lens's
    clicks are undistorted to the pinhole of the same K first."""
    if camera.distortion_model != "equidistant":
        return pixels, camera
    ideal = cv2.fisheye.undistortPoints(pixels.reshape(-1, 1, 2), camera.K,
                                        camera.D.reshape(4, 1), P=camera.K)
    return ideal.reshape(-1, 2), camera._replace(D=np.zeros(5), distortion_model="plumb_bob")


def align(views, camera, table, thresholds, base_in_parent=None):
    """The camera's mount from the views (AlignmentError if refused). base_in_parent:
    base_link's pose in the mount's parent (4x4; None: the parent is base_link or the
    vehicle link, which coincides with it)."""
    points = jaw_tips(views, table)
    check_views(views, points, camera, thresholds)
    clicked = np.array([view.pixel for view in views], dtype=float)
    pixels, pinhole = _pinhole_problem(clicked, camera)
    best = None
    for rvec, tvec in _starts(points, pixels, pinhole):
        refined = _refine(points, pixels, pinhole, rvec, tvec)
        if refined is None:
            continue
        optical = _pose(refined[0], refined[1])
        depth = (points - optical[:3, 3]) @ optical[:3, 2]
        if np.any(depth <= projection.MIN_DEPTH_M):
            continue    # a mirror solution: some jaw tips would be behind the lens
        if best is None or np.sum(refined[2] ** 2) < np.sum(best[2] ** 2):
            best = refined
    if best is None:
        raise AlignmentError("solvePnP found no camera pose with every clicked jaw tip in "
                             "front of the lens: check the clicks and the calibration")
    rvec, tvec, _ = best
    optical = _pose(rvec, tvec)
    # The residuals through the lens as calibrated (the fisheye's too), in image pixels.
    residuals = np.linalg.norm(projection.project(points, optical, camera).pixels - clicked,
                               axis=1)
    link = projection.link_from_optical(optical)
    if base_in_parent is not None:
        link = np.asarray(base_in_parent, dtype=float) @ link
    sigma_mm, sigma_deg = _uncertainty(points, pinhole, rvec, tvec)
    if (not sigma_mm <= thresholds["max_uncertainty_mm"]
            or not sigma_deg <= thresholds["max_uncertainty_deg"]):
        raise AlignmentError(
            "the views fix the camera too weakly: 1 px of click noise gives %.1f mm and "
            "%.2f deg (max_uncertainty_mm %g, max_uncertainty_deg %g); spread the jaw tips "
            "over the picture and add views" % (sigma_mm, sigma_deg,
                                                 thresholds["max_uncertainty_mm"],
                                                 thresholds["max_uncertainty_deg"]))
    return Alignment(optical, link, residuals, float(np.sqrt(np.mean(residuals ** 2))),
                     float(residuals.max()), int(np.argmax(residuals)), sigma_mm, sigma_deg,
                     points)


def parse_views(document, arm_joints, where):
    """Views from a parsed views file (YAML or JSON):

        angles: deg            # or rad
        views:
          - joints: {shoulder_azimuth: 10.0, ...}   # the six arm joints by name
            pixel: [u, v]                          # the jaw tip, px

    DataFileError naming the file and the key for anything else."""
    def fail(key, problem):
        raise DataFileError(where, key, problem)

    if not isinstance(document, dict):
        fail("", "must be a mapping with angles and views")
    for key in document:
        if key not in ("angles", "views"):
            fail(str(key), "is not a key of a views file (angles, views)")
    if document.get("angles") not in ("deg", "rad"):
        fail("angles", "must be deg or rad, not %r" % (document.get("angles"),))
    entries = document.get("views")
    if not isinstance(entries, list):
        fail("views", "must be a list of views, not %r" % (entries,))
    views = []
    for index, entry in enumerate(entries):
        key = "views[%d]" % index
        if not isinstance(entry, dict) or set(entry) != {"joints", "pixel"}:
            fail(key, "must have joints and pixel, and nothing else")
        joints = entry["joints"]
        if not isinstance(joints, dict):
            fail(key + ".joints", "must map joint names to angles")
        for name in joints:
            if name not in arm_joints:
                fail("%s.joints.%s" % (key, name),
                     "is not an arm joint (%s); the jaw does not move the jaw tip"
                     % ", ".join(arm_joints))
        values = []
        for name in arm_joints:
            if name not in joints:
                fail("%s.joints" % key, "has no %s" % name)
            value = joints[name]
            if not schema.is_number(value) or not math.isfinite(value):
                fail("%s.joints.%s" % (key, name), "must be a finite number, not %r" % (value,))
            values.append(float(value))
        pixel = entry["pixel"]
        if (not isinstance(pixel, list) or len(pixel) != 2
                or not all(schema.is_number(p) and math.isfinite(p) for p in pixel)):
            fail(key + ".pixel", "must be [u, v], two finite numbers (px), not %r" % (pixel,))
        q = np.radians(values) if document["angles"] == "deg" else np.array(values)
        views.append(View(tuple(float(a) for a in q), (float(pixel[0]), float(pixel[1]))))
    return views

"""A camera calibration file, as ROS's camera_calibration writes it, read and checked.

cameracalibrator.py's "commit" (or camera_calibration_parsers' writeCalibration) writes
YAML with exactly these keys:

    image_width: 640
    image_height: 480
    camera_name: pilot_camera
    camera_matrix:          {rows: 3, cols: 3, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
    distortion_model: plumb_bob
    distortion_coefficients: {rows: 1, cols: 5, data: [k1, k2, t1, t2, k3]}
    rectification_matrix:   {rows: 3, cols: 3, data: [...]}     # identity for one camera
    projection_matrix:      {rows: 3, cols: 4, data: [...]}

read() checks every key with model/schema.py's rules, so that a bad file is one line
naming the file and the key (raptor_camera stops with it), and what holds between keys:
a K and a P that are pinhole matrices, an R that is a rotation, as many distortion
coefficients as the model has. The result is plain numbers; the node makes the
sensor_msgs/CameraInfo (test/camera/test_calibration.py checks that ROS's own parser
reads the same numbers from the same file). No ROS here.
"""
import collections
import math
import os
import urllib.parse

from raptor_viz.model import data_files, schema
from raptor_viz.model.data_errors import DataFileError

#: Coefficients of each distortion model sensor_msgs/distortion_models names (and
#: image_geometry undistorts): plumb_bob k1 k2 t1 t2 k3; rational_polynomial adds k4 k5
#: k6; equidistant (fisheye) k1 k2 k3 k4.
DISTORTION_COEFFICIENTS = {"plumb_bob": 5, "rational_polynomial": 8, "equidistant": 4}

#: How far R may be from a rotation (|R R^T - I| per element, and |det R - 1|): the
#: calibrator writes 8 significant digits, so a true rotation is off by ~1e-8; 1e-5
#: refuses a matrix that is no rotation and accepts any that was one.
ROTATION_TOLERANCE = 1e-5

Calibration = collections.namedtuple(
    "Calibration", "camera_name width height distortion_model D K R P")


def _matrix(rows, cols):
    """camera_calibration_parsers' matrix: {rows, cols, data: rows*cols numbers}."""
    return schema.Section([
        ("rows", schema.Choice(rows)),
        ("cols", schema.Choice(cols)),
        ("data", schema.List(schema.Number(), length=rows * cols, what="numbers")),
    ])


def _distortion(value, path, context):
    """As many coefficients as the distortion model has, and cols says."""
    model = value["distortion_model"]
    coefficients = value["distortion_coefficients"]
    count = DISTORTION_COEFFICIENTS[model]
    if coefficients["cols"] != count:
        context.fail(path + ["distortion_coefficients", "cols"],
                     "must be %d for distortion_model %s, not %r"
                     % (count, model, coefficients["cols"]))
    if len(coefficients["data"]) != count:
        context.fail(path + ["distortion_coefficients", "data"],
                     "must be a list of %d numbers for distortion_model %s, not %r"
                     % (count, model, coefficients["data"]))


def _pinhole(key, cols):
    """K (3x3) and the left 3x3 of P: fx > 0, fy > 0, a last row of 0 0 1 (what every
    consumer, rviz's Camera display and image_geometry, assumes)."""
    def rule(value, path, context):
        m = value[key]["data"]
        fx, fy = m[0], m[cols + 1]
        if not (fx > 0 and fy > 0):
            context.fail(path + [key, "data"], "must have positive focal lengths fx, fy "
                         "(pixels), not %r, %r" % (fx, fy))
        last = m[2 * cols:2 * cols + 3]
        if list(last) != [0, 0, 1]:
            context.fail(path + [key, "data"], "must have a last row of 0, 0, 1 (a pinhole "
                         "camera matrix), not %s" % ", ".join(repr(v) for v in last))
    return rule


def _rotation(value, path, context):
    r = value["rectification_matrix"]["data"]
    rows = [r[0:3], r[3:6], r[6:9]]
    off = max(abs(sum(rows[i][k] * rows[j][k] for k in range(3)) - (1 if i == j else 0))
              for i in range(3) for j in range(3))
    det = (r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6])
           + r[2] * (r[3] * r[7] - r[4] * r[6]))
    if off > ROTATION_TOLERANCE or abs(det - 1) > ROTATION_TOLERANCE:
        context.fail(path + ["rectification_matrix", "data"],
                     "must be a rotation (orthonormal rows, determinant +1; the identity for "
                     "one camera), not %r" % (r,))


SCHEMA = schema.Section([
    ("image_width", schema.Number(unit="pixels", positive=True, whole=True)),
    ("image_height", schema.Number(unit="pixels", positive=True, whole=True)),
    ("camera_name", schema.Text()),
    ("camera_matrix", _matrix(3, 3)),
    ("distortion_model", schema.Choice(*sorted(DISTORTION_COEFFICIENTS))),
    ("distortion_coefficients", schema.Section([
        ("rows", schema.Choice(1)),
        ("cols", schema.Number(positive=True, whole=True)),
        ("data", schema.List(schema.Number(), what="numbers")),
    ])),
    ("rectification_matrix", _matrix(3, 3)),
    ("projection_matrix", _matrix(3, 4)),
], rules=[_distortion, _pinhole("camera_matrix", 3), _pinhole("projection_matrix", 4),
          _rotation])


def path_of(url):
    """camera_info_url as camera_info_manager takes it: file:///abs/path, or a plain
    path; '' for none. DataFileError (one line) for another scheme (package://, http://:
    not read here, said rather than guessed)."""
    if not url:
        return ""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme == "file":
        if parts.netloc not in ("", "localhost"):
            raise DataFileError(url, "", "is a file:// URL on another host")
        return urllib.parse.unquote(parts.path)
    if parts.scheme:
        raise DataFileError(url, "", "is no file:// URL or path (the camera calibration "
                            "is read from a file)")
    return url


def read(path):
    """The Calibration in `path`; DataFileError (one line: the file, the key, what is
    wrong) for a missing, unreadable or malformed file."""
    where = data_files.shown_path(path)
    if not os.path.isfile(path):
        raise DataFileError(where, "", "no such file (the camera calibration; "
                            "docs/camera.md says how to make it)")
    document = data_files.read_yaml(path, where)
    SCHEMA.check(document, [], schema.Context(where))
    return Calibration(
        camera_name=document["camera_name"],
        width=document["image_width"], height=document["image_height"],
        distortion_model=document["distortion_model"],
        D=[float(v) for v in document["distortion_coefficients"]["data"]],
        K=[float(v) for v in document["camera_matrix"]["data"]],
        R=[float(v) for v in document["rectification_matrix"]["data"]],
        P=[float(v) for v in document["projection_matrix"]["data"]])


def size_problem(calibration, width, height):
    """'' when frames of width x height are what `calibration` was made for, else why
    not (a calibration is for one resolution: K and P are in its pixels)."""
    if (calibration.width, calibration.height) == (width, height):
        return ""
    return ("calibration is for %dx%d pixels, the frames are %dx%d"
            % (calibration.width, calibration.height, width, height))


def field_of_view(calibration):
    """(horizontal, vertical) angle of view (rad) of the undistorted pinhole K."""
    fx, fy = calibration.K[0], calibration.K[4]
    return (2 * math.atan(calibration.width / (2.0 * fx)),
            2 * math.atan(calibration.height / (2.0 * fy)))

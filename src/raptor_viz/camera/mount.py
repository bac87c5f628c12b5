"""Where the camera sits: a mount file (config/camera/NAME.yaml), read and checked.

    camera:
      parent: vehicle          # the link it is fixed to
      xyz: [-0.981, 0.0, 0.957]   # camera_link's origin in parent (m, REP-103)
      rpy: [0.0, 0.45, 0.0]       # camera_link's orientation in parent (rad, URDF)
      source: "where the numbers come from"

urdf/camera.xacro builds two links from it: camera_link (REP-103 body frame: x forward
out of the lens, y left, z up) and camera_optical_frame under it (REP-103 optical: z
forward, x right, y down), the frame of camera/image_raw and camera/camera_info.
parent `vehicle` is the vehicle link when vehicle:= names one, else base_link, which
the vehicle link coincides with (urdf/vehicle.xacro hangs it from base_link with the
identity): a camera on the vehicle stays in the same place with or without a vehicle
drawn. Any other parent must be a link of the URDF.

The alignment command (issue 12, docs/camera.md "Aligning the camera") writes such a
file; raptor_check_launch and xacro (urdf/raptor_data_checks.xacro) refuse a bad one with
the same line, naming the file and the key: a missing key, a value that is not a finite
number, a place beyond EXTENT_M or an angle beyond ANGLE_RAD (below). No ROS here.
"""
import collections
import os

from raptor_viz.model import data_files, schema, validation
from raptor_viz.model.data_errors import DataFileError

#: The camera frame's fixed rotation from camera_link to camera_optical_frame, roll pitch
#: yaw (rad, URDF): REP-103's optical frame (z forward, x right, y down) in the body
#: frame (x forward, y left, z up). urdf/camera.xacro writes the same numbers.
OPTICAL_RPY = (-1.5707963267948966, 0.0, -1.5707963267948966)

#: The parent that follows the vehicle, or base_link without one (see above).
VEHICLE = "vehicle"

Mount = collections.namedtuple("Mount", "parent xyz rpy source")

#: camera_link's place in its parent is within this on each axis (m): the vehicle's
#: bound (validation.VEHICLE_EXTENT_M). A camera hangs from the vehicle or from a link
#: of the arm, so it is never farther from its parent than the largest vehicle is long;
#: 1e300 m is a typing error, and it would put the camera frame, and the overlay, nowhere.
EXTENT_M = validation.VEHICLE_EXTENT_M
#: Each angle of camera_link's rpy is within a full turn either way (rad,
#: validation.VEHICLE_ANGLE_RAD): every orientation has roll, pitch and yaw within
#: [-pi, pi], so a measured or aligned mount never needs more (raptor_align_camera
#: writes them within pi). Beyond it the number is a typing error or degrees given as
#: radians (a pitch of 25 meant 25 deg), and at 1e300 the float's sine and cosine say
#: nothing about the angle that was meant.
ANGLE_RAD = validation.VEHICLE_ANGLE_RAD

SCHEMA = schema.Section([
    ("camera", schema.Section([
        ("parent", schema.Text(identifier=True)),
        ("xyz", schema.List(schema.Number("m", minimum=-EXTENT_M, maximum=EXTENT_M),
                            length=3, what="numbers")),
        ("rpy", schema.List(schema.Number("rad", minimum=-ANGLE_RAD, maximum=ANGLE_RAD),
                            length=3, what="numbers")),
        ("source", schema.Text()),
    ])),
])


def folder():
    return os.path.join(data_files.package_dir(), "config", "camera")


def names():
    """The mount files shipped in config/camera/ (calibrations and stream.yaml are not)."""
    return sorted(os.path.splitext(n)[0] for n in os.listdir(folder())
                  if n.endswith(".yaml") and not n.endswith("_calibration.yaml")
                  and n != "stream.yaml")


def path_of(name_or_path):
    """A name in config/camera/ (pilot_camera) or a file's path -> the file's path;
    DataFileError naming what is there for a name that is not."""
    if "/" in name_or_path:
        return name_or_path
    path = os.path.join(folder(), name_or_path + ".yaml")
    if not os.path.isfile(path):
        raise DataFileError("config/camera/%s.yaml" % name_or_path, "",
                            "no such camera mount (there: %s)" % ", ".join(names()))
    return path


def check(document, where):
    """DataFileError (one line) unless `document` follows SCHEMA."""
    SCHEMA.check(document, [], schema.Context(where))


def read(name_or_path):
    """The Mount of a name in config/camera/ or a file; DataFileError if bad."""
    path = path_of(name_or_path)
    where = data_files.shown_path(path)
    document = data_files.read_yaml(path, where)
    check(document, where)
    camera = document["camera"]
    return Mount(camera["parent"], tuple(float(v) for v in camera["xyz"]),
                 tuple(float(v) for v in camera["rpy"]), camera["source"])


def parent_link(mount, vehicle_loaded):
    """The link camera_link hangs from in the URDF (see the module's text)."""
    if mount.parent == VEHICLE and not vehicle_loaded:
        return "base_link"
    return mount.parent

"""The vehicle around the arm (config/vehicle/*.yaml): boxes and cylinders fixed in the
arm's mount frame, base_link. Validated on load (model/validation.py VEHICLE): a missing
key, an unknown shape type, a size that is not a positive finite number, a pose that is
not finite, or a size or position beyond validation.VEHICLE_EXTENT_M stops the load with one
line naming the file and the key. display.launch's argument check loads it first
(cli/check_launch_args.py), so a bad file stops the whole launch.

A vehicle file may say where the vehicle's altimeter is (altimeter.offset_m: its height
above base_link's origin, m, negative below): raptor_clearance then places the seabed at
range - offset_m below base_link. Without it, altimeter_offset_m is None: the file says
nothing, and nothing is assumed in its place. altimeter.frame_id (optional) is the frame
the altimeter's ranges must carry (altimeter_frame_id; None: not given, not checked)."""
import collections

import numpy as np

from raptor_viz.model import data_files, transforms

Shape = collections.namedtuple("Shape", "name type dimensions pose")
Shape.__doc__ = """One vehicle part: type 'box' (dimensions: x, y, z side lengths) or
'cylinder' (dimensions: radius, length along its z); pose: 4x4 in base_link."""

Vehicle = collections.namedtuple("Vehicle", "name frame shapes path altimeter_offset_m "
                                 "altimeter_frame_id", defaults=(None,))


def default_path():
    return data_files.config_path("generic_workclass.yaml", model="vehicle")


def _shape(name, entry):
    if entry["type"] == "box":
        dimensions = [float(v) for v in entry["size"]]
    else:
        dimensions = [float(entry["radius"]), float(entry["length"])]
    pose = np.eye(4)
    pose[:3, :3] = transforms.rpy_matrix([float(v) for v in entry["rpy"]])
    pose[:3, 3] = [float(v) for v in entry["xyz"]]
    return Shape(name, entry["type"], tuple(dimensions), pose)


def load(path=None):
    """The Vehicle of a vehicle file (default: the generic work-class ROV front)."""
    path = path or default_path()
    section = data_files.load_yaml(None, model="vehicle", path=path)["vehicle"]
    shapes = [_shape(name, entry) for name, entry in section["shapes"].items()]
    altimeter = section.get("altimeter")
    offset = float(altimeter["offset_m"]) if altimeter is not None else None
    frame_id = altimeter.get("frame_id") if altimeter is not None else None
    return Vehicle(section["name"], section["frame"], shapes, path, offset, frame_id)

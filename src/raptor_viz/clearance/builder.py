"""The clearance engine as the package's data make it: config/raptor/clearance.yaml's
thresholds, the hulls of the URDF's meshes (meshes/collision/, or made on demand for a
mesh_dir), allowed_collisions.yaml's matrix and a vehicle file. One builder, so that
raptor_clearance, the preview (reach/preview.py) and `make bench` (bench/clearance.py)
check the same pairs with the same geometry. Pure: no ROS, no Qt.

Engines also keeps an engine for each set of joints a joint state may lack: a publisher
of the thesis's time (Code 5.7, raptor_sim_publisher) sends the six arm joints and no jaw.
"""
import collections
import os

from raptor_viz.clearance import allowed, arm_geometry, engine as engine_module, frames
from raptor_viz.clearance import thresholds as thresholds_module, vehicle as vehicle_module
from raptor_viz.model import data_files

#: The frame the engine reports points in: the arm's mount frame, the URDF's root.
BASE = frames.BASE


def vehicle_path(value):
    """A vehicle as the launch files and nodes name it (display.launch's vehicle:=) -> a
    file path, or None for none. A bare name is config/vehicle/NAME.yaml; anything with a
    slash or ending in .yaml is a path."""
    value = str(value or "").strip()
    if not value:
        return None
    if os.sep in value or value.endswith(".yaml"):
        return value
    return data_files.config_path(value + ".yaml", model="vehicle")


def links_moved_by(urdf, joints):
    """Every link whose pose depends on one of the joints: their child links (and those
    of the joints that mimic them) and everything below."""
    joints = set(joints)
    children = collections.defaultdict(list)
    for joint in urdf.joints.values():
        children[joint.parent].append(joint.child)
    queue = [j.child for j in urdf.joints.values() if j.type != "fixed" and (
        j.name in joints or (j.mimic is not None and j.mimic.joint in joints))]
    found = set()
    while queue:
        link = queue.pop()
        if link not in found:
            found.add(link)
            queue += children[link]
    return found


class Engines(object):
    """The clearance engine of the whole arm, and of the arm without the links whose
    joints a joint state does not give (made on first need, kept). Without a joint's
    value its links' poses are unknown, so they are left out and said to be, rather
    than drawn at a made-up value (raptor_state_publisher gives them no tf either).

    urdf: UrdfModel; hulls: {link: [Hull]}; limits: Thresholds; allowed_pairs: pairs not
    to check; vehicle: Vehicle or None."""

    def __init__(self, urdf, hulls, limits, allowed_pairs=(), vehicle=None):
        self.urdf, self.hulls, self.limits = urdf, hulls, limits
        self.allowed_pairs = [tuple(pair) for pair in allowed_pairs]
        self.vehicle = vehicle
        self.full = self._make(())
        self.joint_names = self.full.frames.joint_names
        self._partial = {}

    def _make(self, excluded):
        hulls = {link: h for link, h in self.hulls.items() if link not in excluded}
        allowed_pairs = [p for p in self.allowed_pairs if not set(p) & set(excluded)]
        return engine_module.ClearanceEngine(self.urdf, hulls, self.limits,
                                             allowed=allowed_pairs, vehicle=self.vehicle,
                                             base=BASE)

    def for_missing(self, missing):
        """(engine, sorted links left out) for joints without a value."""
        if not missing:
            return self.full, []
        key = frozenset(missing)
        if key not in self._partial:
            excluded = sorted(links_moved_by(self.urdf, key) & set(self.hulls))
            self._partial[key] = (self._make(excluded), excluded)
        return self._partial[key]


def build_engines(urdf, vehicle_name):
    """(Engines, Thresholds, Vehicle or None) from the package's data and a vehicle as
    vehicle_path() takes it ("" for none). A bad data file raises DataFileError (one
    line naming the file and key)."""
    limits = thresholds_module.load()
    path = vehicle_path(vehicle_name)
    vehicle = vehicle_module.load(path) if path is not None else None
    hulls = arm_geometry.link_hulls(urdf, limits.hull_part_gap_m)
    engines = Engines(urdf, hulls, limits, allowed.allowed_pairs(allowed.load()), vehicle)
    return engines, limits, vehicle

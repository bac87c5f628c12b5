"""Reads an expanded URDF and computes its link poses, independently of the D-H model.

Used by the tests (zero pose, reach) to check the URDF itself, and by the FK rostest to
name each D-H frame's URDF counterpart. Only what the Raptor uses: revolute, prismatic
and fixed joints, mimic joints, a tree rooted at one link. Numbers are parsed with
float(), which ignores the locale.
"""
import collections
import xml.etree.ElementTree as ElementTree

import numpy as np

from raptor_viz.model import transforms

Joint = collections.namedtuple(
    "Joint", "name type parent child xyz rpy axis lower upper velocity effort mimic")
Mimic = collections.namedtuple("Mimic", "joint multiplier offset")
#: A link's mesh visual: its file, origin in the link frame (xyz, rpy) and scale.
Visual = collections.namedtuple("Visual", "filename xyz rpy scale")


def _vector(element, attribute, default):
    if element is None or element.get(attribute) is None:
        return np.array(default, dtype=float)
    return np.array([float(v) for v in element.get(attribute).split()], dtype=float)


def _rgba(color):
    """The four numbers of a <color rgba="...">; None without one, or not four numbers."""
    try:
        rgba = tuple(float(v) for v in color.get("rgba").split())
    except (AttributeError, ValueError):
        return None
    return rgba if len(rgba) == 4 else None


def _parse_joint(element):
    origin = element.find("origin")
    limit = element.find("limit")
    mimic = element.find("mimic")

    def limit_value(name):
        return None if limit is None or limit.get(name) is None else float(limit.get(name))

    return Joint(
        name=element.get("name"), type=element.get("type"),
        parent=element.find("parent").get("link"), child=element.find("child").get("link"),
        xyz=_vector(origin, "xyz", [0, 0, 0]), rpy=_vector(origin, "rpy", [0, 0, 0]),
        axis=_vector(element.find("axis"), "xyz", [1, 0, 0]),
        lower=limit_value("lower"), upper=limit_value("upper"),
        velocity=limit_value("velocity"), effort=limit_value("effort"),
        mimic=None if mimic is None else Mimic(
            mimic.get("joint"), float(mimic.get("multiplier", 1.0)),
            float(mimic.get("offset", 0.0))))


class UrdfModel(object):
    """The joints and links of one URDF document."""

    def __init__(self, xml_text):
        root = ElementTree.fromstring(xml_text)
        self.name = root.get("name")
        self.links = [link.get("name") for link in root.findall("link")]
        self.joints = collections.OrderedDict(
            (j.name, j) for j in (_parse_joint(e) for e in root.findall("joint")))
        self.link_elements = {link.get("name"): link for link in root.findall("link")}
        # the document's named materials: a visual may give its colour by name only
        self.materials = {m.get("name"): _rgba(m.find("color")) for m in root.findall("material")}
        self._joint_to_child = {j.child: j for j in self.joints.values()}
        roots = [link for link in self.links if link not in self._joint_to_child]
        if len(roots) != 1:
            raise ValueError("expected one root link, found %s" % roots)
        self.root = roots[0]

    def visual_rgba(self, link):
        """(r, g, b, a) of the link's visual: its material's own colour, else the colour of
        the document's material of that name; None without one (or not four numbers)."""
        material = self.link_elements[link].find("visual/material")
        if material is None:
            return None
        colour = material.find("color")
        if colour is not None:      # its own colour, even a bad one: no other was meant
            return _rgba(colour)
        return self.materials.get(material.get("name"))

    def visual(self, link):
        """The link's mesh Visual; None without one."""
        element = self.link_elements[link].find("visual")
        mesh = None if element is None else element.find("geometry/mesh")
        if mesh is None:
            return None
        origin = element.find("origin")

        def vector(attribute, default):
            text = None if origin is None else origin.get(attribute)
            return tuple(float(v) for v in (text or default).split())
        scale = tuple(float(v) for v in (mesh.get("scale") or "1 1 1").split())
        return Visual(mesh.get("filename"), vector("xyz", "0 0 0"), vector("rpy", "0 0 0"),
                      scale)

    def movable_joints(self):
        """Joints that take a value from a JointState (not fixed, not mimic)."""
        return [j for j in self.joints.values() if j.type != "fixed" and j.mimic is None]

    def links_moved_by(self, joint):
        """The links a joint moves, in tree order: its child, the child of every joint
        that mimics it (the jaw's second finger), and every link below those."""
        below = collections.defaultdict(list)
        for candidate in self.joints.values():
            below[candidate.parent].append(candidate.child)
        todo = [self.joints[joint].child] + [
            j.child for j in self.joints.values() if j.mimic is not None and j.mimic.joint == joint]
        result = []
        while todo:
            link = todo.pop(0)
            if link not in result:
                result.append(link)
                todo.extend(below[link])
        return result

    def chain(self, tip):
        """Joints from the root to `tip`, root first."""
        joints = []
        link = tip
        while link != self.root:
            joint = self._joint_to_child[link]
            joints.append(joint)
            link = joint.parent
        return joints[::-1]

    def _joint_value(self, joint, positions, count):
        if joint.mimic is not None:
            master = self._joint_value(self.joints[joint.mimic.joint], positions, count)
            return joint.mimic.multiplier * master + joint.mimic.offset
        return np.broadcast_to(np.asarray(positions.get(joint.name, 0.0), dtype=float),
                               (count,))

    def link_poses(self, tip, positions, base=None):
        """Pose of `tip` in `base` (default the root) for each configuration: (N, 4, 4).

        positions: joint name -> value or array of N values; missing joints are at 0.
        """
        count = max([np.size(v) for v in positions.values()] + [1])
        pose = np.broadcast_to(np.eye(4), (count, 4, 4)).copy()
        for joint in self.chain(tip):
            origin = np.eye(4)
            origin[:3, :3] = transforms.rpy_matrix(joint.rpy)
            origin[:3, 3] = joint.xyz
            pose = pose @ origin
            if joint.type in ("revolute", "continuous", "prismatic"):
                value = self._joint_value(joint, positions, count)
                motion = np.broadcast_to(np.eye(4), (count, 4, 4)).copy()
                if joint.type == "prismatic":
                    unit = joint.axis / np.linalg.norm(joint.axis)
                    motion[:, :3, 3] = value[:, None] * unit
                else:
                    motion[:, :3, :3] = transforms.axis_angle_matrices(joint.axis, value)
                pose = pose @ motion
            elif joint.type != "fixed":
                raise ValueError("unsupported joint type %r" % joint.type)
        if base is not None and base != self.root:
            pose = np.linalg.inv(self.link_poses(base, positions)) @ pose
        return pose

    def joint_axis_in_root(self, joint_name, positions):
        """A joint's axis in the root frame, (N, 3)."""
        joint = self.joints[joint_name]
        parent_pose = self.link_poses(joint.parent, positions)
        direction = transforms.rpy_matrix(joint.rpy) @ (joint.axis / np.linalg.norm(joint.axis))
        return parent_pose[:, :3, :3] @ direction


def read(xml_text, param):
    """The UrdfModel of the URDF in the parameter `param`; ValueError "<param>: not a URDF:
    <why>" when it is no XML or no tree of links, one line that names the parameter."""
    try:
        return UrdfModel(xml_text)
    except (ElementTree.ParseError, ValueError) as error:
        raise ValueError("%s: not a URDF: %s" % (param, error))

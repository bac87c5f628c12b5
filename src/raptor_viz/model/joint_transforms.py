"""robot_state_publisher's arithmetic for the URDF's joints, without ROS.

For each joint, the transform parent link -> child link is origin(xyz, rpy) followed by
the joint's motion (rotation about its axis, or translation along it), exactly as
robot_state_publisher computes it with KDL; fixed joints give one constant transform
(tf_static), mimic joints follow their master (value = multiplier * master + offset).
Poses are (translation (x, y, z), unit quaternion (x, y, z, w)), as tf carries them.

Plain floats and math, not numpy: one JointState is 9 small transforms, where numpy's
per-call overhead would cost more than the arithmetic (bench/fk.py measures both).
"""
import collections
import math

from raptor_viz.model import transforms

Transform = collections.namedtuple("Transform", "parent child translation rotation")


class _MovingJoint(object):
    __slots__ = ("name", "parent", "child", "prismatic", "xyz", "origin_q", "axis",
                 "axis_in_parent", "master", "multiplier", "offset")


class JointTransforms(object):
    """The tf tree of one URDF (a raptor_viz.model.urdf_model.UrdfModel).

    static: the fixed joints' transforms, constant.
    moving(positions): the other joints' transforms for a name -> value mapping.
    """

    def __init__(self, model):
        self.static = []
        self._moving = []
        for joint in model.joints.values():
            rotation = transforms.rpy_matrix(joint.rpy).tolist()
            origin_q = transforms.quaternion_from_rpy(joint.rpy)
            xyz = tuple(float(v) for v in joint.xyz)
            if joint.type == "fixed":
                self.static.append(Transform(joint.parent, joint.child, xyz, origin_q))
                continue
            if joint.type not in ("revolute", "continuous", "prismatic"):
                raise ValueError("joint %s: unsupported type %r" % (joint.name, joint.type))
            norm = math.sqrt(sum(float(v) ** 2 for v in joint.axis))
            if norm == 0.0:
                raise ValueError("joint %s: axis has zero length" % joint.name)
            moving = _MovingJoint()
            moving.name, moving.parent, moving.child = joint.name, joint.parent, joint.child
            moving.prismatic = joint.type == "prismatic"
            moving.xyz, moving.origin_q = xyz, origin_q
            moving.axis = tuple(float(v) / norm for v in joint.axis)
            moving.axis_in_parent = tuple(
                sum(rotation[i][k] * moving.axis[k] for k in range(3)) for i in range(3))
            mimic = joint.mimic
            moving.master = joint.name if mimic is None else mimic.joint
            moving.multiplier = 1.0 if mimic is None else mimic.multiplier
            moving.offset = 0.0 if mimic is None else mimic.offset
            self._moving.append(moving)
        for moving in self._moving:
            master = model.joints.get(moving.master)
            if master is None:
                raise ValueError("joint %s mimics %s, which is not in the URDF"
                                 % (moving.name, moving.master))
            if master.mimic is not None:
                raise ValueError("joint %s mimics %s, itself a mimic joint: unsupported"
                                 % (moving.name, moving.master))

    @property
    def moving_joint_names(self):
        return [j.name for j in self._moving]

    @property
    def input_names(self):
        """The joint names whose values moving() uses (every master, mimic or not)."""
        return {j.master for j in self._moving}

    def moving(self, positions):
        """Transforms of the moving joints whose value (or master's value) is in
        `positions` and finite. Others are left out, as robot_state_publisher leaves out
        joints a JointState does not name: their links keep their last tf, which ages.
        Returns (transforms, names of joints left out because their value is not finite).
        """
        result = []
        not_finite = []
        for joint in self._moving:
            value = positions.get(joint.master)
            if value is None:
                continue
            if not math.isfinite(value):
                not_finite.append(joint.name)
                continue
            q = joint.multiplier * value + joint.offset
            if joint.prismatic:
                a = joint.axis_in_parent
                xyz = joint.xyz
                result.append(Transform(joint.parent, joint.child,
                                            (xyz[0] + a[0] * q, xyz[1] + a[1] * q,
                                             xyz[2] + a[2] * q), joint.origin_q))
            else:
                s = math.sin(0.5 * q)
                a = joint.axis
                motion = (a[0] * s, a[1] * s, a[2] * s, math.cos(0.5 * q))
                result.append(Transform(joint.parent, joint.child, joint.xyz,
                                            transforms.quaternion_multiply(joint.origin_q, motion)))
        return result, not_finite

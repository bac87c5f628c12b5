"""Every link's pose in the arm's base frame for one joint state, from the URDF: the tf
tree's arithmetic (raptor_viz.model.joint_transforms, what raptor_state_publisher sends),
composed from the base down."""
import collections
import math

import numpy as np

from raptor_viz.model import joint_transforms, transforms

#: The arm's base frame: the clearance engine's poses, raptor/clearance's frame_id.
BASE = "base_link"


class LinkFrames(object):
    """Link poses below `base` (default BASE) of a UrdfModel."""

    def __init__(self, model, base=BASE):
        if base not in model.links:
            raise ValueError("the URDF has no link %r" % base)
        self.base = base
        self._transforms = joint_transforms.JointTransforms(model)
        children = collections.defaultdict(list)
        for joint in model.joints.values():
            children[joint.parent].append(joint)
        self._order = []          # (parent, child), parents before children
        queue = [base]
        while queue:
            link = queue.pop(0)
            for joint in children[link]:
                self._order.append((joint.parent, joint.child))
                queue.append(joint.child)
        self.links = [base] + [child for _, child in self._order]
        below = set(self._order)
        self._static = {(t.parent, t.child): transforms.homogeneous(t.translation, t.rotation)
                        for t in self._transforms.static if (t.parent, t.child) in below}
        masters = {}
        for joint in model.joints.values():
            if (joint.parent, joint.child) in below and joint.type != "fixed":
                masters[joint.name] = joint.mimic.joint if joint.mimic else joint.name
        #: the joint values a pose needs: the masters of the moving joints below base
        self.joint_names = sorted(set(masters.values()))

    def poses(self, positions):
        """{link: 4x4 pose in base}. positions: joint name -> value; every joint of
        joint_names must be there and finite (ValueError naming it otherwise)."""
        for name in self.joint_names:
            value = positions.get(name)
            if value is None:
                raise ValueError("no value for joint %s" % name)
            if not math.isfinite(value):
                raise ValueError("joint %s is %r, not a finite number" % (name, value))
        moving, _ = self._transforms.moving(positions)
        step = dict(self._static)
        for t in moving:
            step[(t.parent, t.child)] = transforms.homogeneous(t.translation, t.rotation)
        poses = {self.base: np.eye(4)}
        for parent, child in self._order:
            poses[child] = poses[parent] @ step[(parent, child)]
        return poses

"""Maximum horizontal reach over the joint limits, and the tool length it implies.

The data sheet's 1.64 m maximum horizontal reach (thesis Figure 4.2, section 6.3) is the
only measure of the tool that the thesis gives; docs/kinematics.md derives the tool
length from it with tool_length_for_reach() and the tests check the model against it.
"""
import math

import numpy as np

#: Joints that change the horizontal distance of tool0 from the azimuth axis. Azimuth
#: turns the whole arm about that axis and wrist rotate turns tool0 about its own origin.
REACH_JOINTS = ("shoulder_elevation", "elbow_pivot", "wrist_pitch", "wrist_yaw")


def _grid(bounds, step):
    return [np.arange(low, high + step / 2, step) for low, high in bounds]


def _clip(bounds, centre, half_width):
    return [(max(low, c - half_width), min(high, c + half_width))
            for (low, high), c in zip(bounds, centre)]


def max_horizontal_reach(tool_position, bounds, coarse_step=math.radians(4.0),
                         refinements=4):
    """Searches a grid over `bounds`, then refines around the best point.

    tool_position: function (N, len(bounds)) array -> (N, 3) positions of tool0.
    bounds: [(lower, upper), ...] per joint, radians. Returns (reach, best_joints).
    Each refinement shrinks the step five-fold around the best point so far, which is
    enough because the reach is smooth and has one maximum over the Raptor's limits.
    """
    step = coarse_step
    region = list(bounds)
    best_reach, best = -1.0, None
    for _ in range(refinements + 1):
        axes = _grid(region, step)
        mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(bounds))
        positions = tool_position(mesh)
        radius = np.hypot(positions[:, 0], positions[:, 1])
        index = int(np.argmax(radius))
        if radius[index] > best_reach:
            best_reach, best = float(radius[index]), mesh[index]
        region = _clip(bounds, best, 2 * step)
        step /= 5.0
    return best_reach, best


def tool_length_for_reach(offsets_urdf, reach, elbow):
    """Tool length (m) that makes the arm reach `reach` horizontally with the elbow at
    `elbow` (rad), arm and wrist stretched out level (docs/kinematics.md, "Tool length").

    offsets_urdf: joint offsets in base_link axes, metres (kinematics.joint_offsets_urdf).
    Level means: the shoulder-to-wrist-pitch line and the wrist are horizontal, which
    elevation and pitch can both reach within their limits for the Raptor.
    """
    shoulder = offsets_urdf["shoulder_elevation"]
    upper_arm = offsets_urdf["elbow_pivot"][[0, 2]]
    forearm = offsets_urdf["wrist_pitch"][[0, 2]]
    wrist = offsets_urdf["wrist_yaw"]
    # The elbow turns the forearm about -y: in the x-z plane, counter-clockwise by `elbow`.
    c, s = math.cos(elbow), math.sin(elbow)
    forearm_turned = np.array([c * forearm[0] - s * forearm[1], s * forearm[0] + c * forearm[1]])
    shoulder_to_pitch = float(np.linalg.norm(upper_arm + forearm_turned))
    wrist_length = math.hypot(wrist[0], wrist[2])
    # The lateral offset of the yaw axis adds in quadrature to the level length.
    level = math.sqrt(reach ** 2 - wrist[1] ** 2)
    return level - shoulder[0] - shoulder_to_pitch - wrist_length

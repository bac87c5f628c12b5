"""Rotations and rigid transforms: URDF roll-pitch-yaw, axis-angle, quaternions (x, y,
z, w, as tf carries them) and 4x4 homogeneous matrices. The one place for this maths;
model, link, display and the nodes ask here. Pure: numpy and math only.
"""
import math

import numpy as np


def rpy_matrix(rpy):
    """URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    roll, pitch, yaw = rpy
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def axis_angle_matrices(axis, angles):
    """Rotations about a unit axis by each angle (Rodrigues): shape (N, 3, 3)."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    angles = np.asarray(angles, dtype=float)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


def quaternion_from_matrix(m):
    """(x, y, z, w) of a 3x3 rotation matrix, w >= 0 (Shepperd's method: divides by the
    largest of the four candidates, so it stays accurate for every rotation)."""
    m = [[float(v) for v in row] for row in m]   # numpy or lists; plain floats after
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s,
             0.25 * s)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2])
        q = (0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s,
             (m[2][1] - m[1][2]) / s)
    elif m[1][1] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2])
        q = ((m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s,
             (m[0][2] - m[2][0]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1])
        q = ((m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s,
             (m[1][0] - m[0][1]) / s)
    return q if q[3] >= 0.0 else tuple(-v for v in q)


def quaternion_from_rpy(rpy):
    """(x, y, z, w) of a URDF origin's fixed-axis roll, pitch, yaw."""
    return quaternion_from_matrix(rpy_matrix(rpy))


def quaternion_multiply(a, b):
    """Hamilton product a * b of (x, y, z, w) quaternions: rotate by b, then by a."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def homogeneous(translation, quaternion):
    """4x4 pose from a translation (x, y, z) and a unit quaternion (x, y, z, w), as tf
    carries them."""
    x, y, z, w = quaternion
    matrix = np.eye(4)
    matrix[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    matrix[:3, 3] = translation
    return matrix


def translation_quaternion(matrix):
    """The translation (x, y, z) and unit quaternion (x, y, z, w) of a 4x4 pose, as plain
    floats: homogeneous()'s inverse, for a tf transform or a geometry_msgs/Pose."""
    return tuple(float(v) for v in matrix[:3, 3]), quaternion_from_matrix(matrix[:3, :3])


def rotation_error(r_a, r_b):
    """Angle (rad) of the rotation from r_a to r_b, per pair: (..., 3, 3) -> (...).

    atan2 of the skew and symmetric parts stays accurate near zero, where
    arccos((trace - 1) / 2) loses half the digits (1e-8 rad resolution).
    """
    relative = np.swapaxes(r_a, -1, -2) @ r_b
    skew = np.stack([relative[..., 2, 1] - relative[..., 1, 2],
                     relative[..., 0, 2] - relative[..., 2, 0],
                     relative[..., 1, 0] - relative[..., 0, 1]], axis=-1)
    trace = relative[..., 0, 0] + relative[..., 1, 1] + relative[..., 2, 2]
    return np.arctan2(np.linalg.norm(skew, axis=-1) / 2.0, (trace - 1.0) / 2.0)

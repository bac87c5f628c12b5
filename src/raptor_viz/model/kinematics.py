"""Denavit-Hartenberg forward kinematics of the Raptor (the thesis's MATLAB Kinematics.m).

The table has the structure of thesis Table 3.1 (alpha = 90, 0, 0, 90, -90, 0 deg); its
numbers are derived here from the measured joint offsets (config/raptor/kinematics.yaml,
thesis Table 4.1) so that the D-H model and the URDF cannot drift apart. Where the
measured geometry needs an entry that Table 3.1 leaves at zero, it is added and listed in
DEVIATIONS (see docs/kinematics.md):

  d1        the shoulder pivot sits 184.13 mm above the azimuth origin;
  d4        the wrist-yaw axis is offset 2.26 mm laterally from the arm's plane;
  theta_off constant angles between the D-H zero and the URDF zero pose (arm folded).

Frames: D-H frame 0 is base_link (REP-103: x forward, z up along the azimuth axis);
D-H frame 6 is tool0 (z out of the jaws along the wrist-rotate axis, origin at the
jaw tip). Joint i's angle q_i turns about z_{i-1}, in the same sense as the URDF joint.
"""
import collections
import math

import numpy as np

from raptor_viz.model import data_files, joints, validation
from raptor_viz.model.data_errors import DataFileError

#: The six arm joints, base to tool: the registry's revolute joints (D-H joints 1-6).
ARM_JOINTS = joints.load().of_kind("revolute")
if len(ARM_JOINTS) != 6:
    raise DataFileError(data_files.shown_path(data_files.config_path("joints.yaml")),
                        "joints", "must have 6 revolute joints for the D-H model, not %d"
                        % len(ARM_JOINTS))

#: Entries that Table 3.1 leaves at zero but the measured geometry needs.
DEVIATIONS = ("d1", "d4", "theta_offset")

DHTable = collections.namedtuple("DHTable", "a alpha d theta_offset")
DHTable.__doc__ = """Per-joint D-H parameters, arrays of 6: a, d in metres; alpha,
theta_offset in radians. Joint i's theta is q_i + theta_offset[i]."""


def cad_to_urdf(geometry):
    """The matrix from kinematics.yaml that turns CAD millimetres into URDF metres."""
    frame = geometry["cad_frame"]
    return np.asarray(frame["to_urdf"], dtype=float) * float(frame["unit_m"])


def joint_offsets_urdf(geometry):
    """Joint origins relative to the previous joint, in base_link axes, metres."""
    to_urdf = cad_to_urdf(geometry)
    offsets = geometry["joint_offsets_mm"]
    return {name: to_urdf @ np.asarray(offsets[name], dtype=float) for name in ARM_JOINTS}


def _plane_angle(vector):
    """Angle of a vector in the arm's plane, measured in D-H frame 1's x1-y1 axes
    (x1 = base x, y1 = base z at q1 = 0)."""
    return math.atan2(vector[2], vector[0])


def _label(where):
    return where or data_files.shown_path(data_files.config_path("kinematics.yaml"))


def dh_table_from_geometry(geometry, where=None):
    """Derives the D-H table from the measured joint offsets (docs/kinematics.md), after
    checking the parsed kinematics.yaml (where: how an error names it; default the
    package's file).

    Assumes the Raptor's axis layout: azimuth about z; elevation, elbow and wrist pitch
    about -y; wrist yaw about -x and wrist rotate about -z at the zero pose, which is
    what alpha = (90, 0, 0, 90, -90, 0) deg in Table 3.1 implies.
    """
    where = _label(where)
    validation.validate("kinematics.yaml", geometry, where,
                        {name: joint.kind for name, joint in joints.load().items()})
    off = joint_offsets_urdf(geometry)
    shoulder, upper_arm = off["shoulder_elevation"], off["elbow_pivot"]
    forearm, wrist = off["wrist_pitch"], off["wrist_yaw"]

    def refuse(name, needs):
        raise DataFileError(where, "joint_offsets_mm.%s" % name, "must %s for the D-H model, "
                            "not %r" % (needs, geometry["joint_offsets_mm"][name]))

    for name in ARM_JOINTS[1:4]:   # D-H joints 2-4: the parallel axes (alpha2 = alpha3 = 0)
        if abs(off[name][1]) > 1e-12:
            refuse(name, "lie in the arm's plane (no lateral offset)")
    if abs(wrist[0]) > 1e-12:
        refuse("wrist_yaw", "have no forward offset (the yaw axis lies below the pitch axis)")
    for name in (ARM_JOINTS[0], ARM_JOINTS[5]):   # azimuth and rotate
        if np.any(np.abs(off[name]) > 1e-12):
            refuse(name, "be [0, 0, 0] (the joint turns about its parent's origin)")
    tool = float(geometry["tool_length_mm"]) * float(geometry["cad_frame"]["unit_m"])

    upper_arm_angle = _plane_angle(upper_arm)
    forearm_angle = _plane_angle(forearm)
    wrist_angle = _plane_angle(wrist)
    a = np.array([shoulder[0], math.hypot(upper_arm[0], upper_arm[2]),
                  math.hypot(forearm[0], forearm[2]), math.hypot(wrist[0], wrist[2]),
                  0.0, 0.0])
    # d4: along z3 = -y from the pitch axis to the yaw axis's common normal.
    d = np.array([shoulder[2], 0.0, 0.0, -wrist[1], 0.0, tool])
    alpha = np.radians([90.0, 0.0, 0.0, 90.0, -90.0, 0.0])
    theta_offset = np.array([
        0.0,                              # x1 points forward at q1 = 0
        upper_arm_angle,                  # x2 along the upper arm (near vertical)
        forearm_angle - upper_arm_angle,  # x3 along the folded forearm
        wrist_angle - forearm_angle,      # x4 down the wrist-pitch housing
        -math.pi / 2.0,                   # z5 (rotate axis) continues down the wrist
        0.0,                              # x6 = x5: tool0's x is base y at zero pose
    ])
    return DHTable(a=a, alpha=alpha, d=d, theta_offset=theta_offset)


def load_dh_table():
    """The D-H table of the package's own geometry file."""
    return dh_table_from_geometry(data_files.load_yaml("kinematics.yaml"))


def dh_matrices(theta, d, a, alpha):
    """A_i of eq. 3.18 = Rz(theta) Tz(d) Tx(a) Rx(alpha), broadcast over theta (..., )."""
    theta = np.asarray(theta, dtype=float)
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    out = np.zeros(theta.shape + (4, 4))
    out[..., 0, 0] = ct
    out[..., 0, 1] = -st * ca
    out[..., 0, 2] = st * sa
    out[..., 0, 3] = a * ct
    out[..., 1, 0] = st
    out[..., 1, 1] = ct * ca
    out[..., 1, 2] = -ct * sa
    out[..., 1, 3] = a * st
    out[..., 2, 1] = sa
    out[..., 2, 2] = ca
    out[..., 2, 3] = d
    out[..., 3, 3] = 1.0
    return out


def _as_batch(q):
    q = np.asarray(q, dtype=float)
    single = q.ndim == 1
    q = np.atleast_2d(q)
    if q.shape[-1] != 6:
        raise ValueError("expected 6 joint angles per configuration, got %d" % q.shape[-1])
    return q, single


def forward_frames(q, table):
    """T_0^i for i = 0..6 (eq. 3.16): shape (N, 7, 4, 4), or (7, 4, 4) for one vector q."""
    q, single = _as_batch(q)
    frames = np.empty((q.shape[0], 7, 4, 4))
    frames[:, 0] = np.eye(4)
    for i in range(6):
        a_i = dh_matrices(q[:, i] + table.theta_offset[i], table.d[i], table.a[i],
                          table.alpha[i])
        frames[:, i + 1] = frames[:, i] @ a_i
    return frames[0] if single else frames


def forward(q, table):
    """T_0^6 = A1...A6 (eq. 3.19): tool0 in base_link, (N, 4, 4) or (4, 4)."""
    q, single = _as_batch(q)
    result = np.broadcast_to(np.eye(4), (q.shape[0], 4, 4))
    for i in range(6):
        result = result @ dh_matrices(q[:, i] + table.theta_offset[i], table.d[i],
                                      table.a[i], table.alpha[i])
    return result[0] if single else result

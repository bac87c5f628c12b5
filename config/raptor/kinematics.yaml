# Geometry of the Kraft Raptor FFM, as measured on the manufacturer's CAD model.
# Source: thesis (Sunde 2014) Table 4.1, "Joint position" column: where each joint sits
# relative to the previous joint. One source of truth: the URDF (urdf/raptor_macro.xacro),
# the D-H model (src/raptor_viz/model/kinematics.py) and the meshes all read this file.
#
# Frame of the numbers below: the CAD frame, millimetres, the arm at its zero pose
# (upper arm vertical, forearm folded down, gripper pointing down).
#   CAD x: forward, CAD y: up, CAD z: lateral (to starboard, so that x, y, z is right-handed).
cad_frame:
  unit_m: 0.001
  # The one place where CAD axes become REP-103 axes (x forward, y left, z up):
  # row i is URDF axis i written in CAD axes, i.e. p_urdf = to_urdf * p_cad * unit_m.
  #   x_urdf = x_cad, y_urdf = -z_cad, z_urdf = y_cad   (a +90 deg rotation about x).
  to_urdf: [[1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0],
            [0.0, 1.0, 0.0]]

# Joint origins, each relative to the previous joint's origin, CAD frame, mm.
joint_offsets_mm:
  # Table 4.1 "Link-1": the azimuth turret turns about the base's origin.
  shoulder_azimuth: [0.0, 0.0, 0.0]
  # Table 4.1 "Link-3": the shoulder-elevation pivot, on the turret.
  shoulder_elevation: [152.96, 184.13, 0.0]
  # Table 4.1 "Link-8": the elbow pivot, at the top of the (vertical) upper arm.
  elbow_pivot: [5.60, 662.93, 0.0]
  # Table 4.1 "Link-9": the wrist-pitch axis, at the lower end of the folded forearm.
  wrist_pitch: [139.96, -375.69, 0.0]
  # Table 4.1 "Link-10": the wrist-yaw axis. The 2.26 mm lateral offset is Table 4.1's
  # joint position; the table's global position for Link-10 drops it (z = 0), which is
  # inconsistent with its own joint column. We keep the measured joint offset.
  wrist_yaw: [0.0, -120.62, 2.26]
  # Not in Table 4.1: the wrist-rotate axis passes through the wrist-yaw axis
  # (Table 3.1: a5 = d5 = 0), so the rotate joint is placed on the yaw joint.
  wrist_rotate: [0.0, 0.0, 0.0]

# Wrist-yaw axis to jaw tip (tool0), along the wrist-rotate axis, mm.
# Not in the thesis. Derived from the data sheet's 1.64 m maximum horizontal reach
# (thesis Figure 4.2, section 6.3: reached with the elbow at 120 deg); the derivation
# is in docs/kinematics.md ("Tool length") and is re-checked by test/dev/test_reach.py.
tool_length_mm: 360.0

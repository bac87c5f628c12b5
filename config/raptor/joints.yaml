# The Raptor's joints: the one list of their names, read by raptor_viz.model.joints (the
# joint registry) and asked by every module that needs a name, an order, a kind or a unit.
# Order: base to tool, which is also the order of the seven values in a serial frame
# (docs/protocol.md) and of the six D-H joints (the revolute ones, docs/kinematics.md).
# The URDF (urdf/raptor_macro.xacro) names the same joints; test/model/test_joints.py
# checks that both agree. Limits are in joint_limits.yaml, keyed by these names.
#
# type: revolute (values in rad) or prismatic (values in m), as in the URDF.
# display_unit: what people read: deg for revolute joints, mm for the jaw.
# display_name: how the console and the 3D view label the joint.
joints:
  - {name: shoulder_azimuth,   type: revolute,  display_unit: deg, display_name: shoulder azimuth}
  - {name: shoulder_elevation, type: revolute,  display_unit: deg, display_name: shoulder elevation}
  - {name: elbow_pivot,        type: revolute,  display_unit: deg, display_name: elbow pivot}
  - {name: wrist_pitch,        type: revolute,  display_unit: deg, display_name: wrist pitch}
  - {name: wrist_yaw,          type: revolute,  display_unit: deg, display_name: wrist yaw}
  - {name: wrist_rotate,       type: revolute,  display_unit: deg, display_name: wrist rotate}
  # The opening between the jaw faces; the right jaw follows as a URDF mimic joint.
  - {name: jaw,                type: prismatic, display_unit: mm,  display_name: jaw opening}

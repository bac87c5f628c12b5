# Where the pilot camera sits: camera_link's pose in `parent` (REP-103 body frame of the
# camera: x forward out of the lens, y left, z up). urdf/camera.xacro hangs camera_link
# there and camera_optical_frame (z forward, x right, y down: the frame of
# camera/image_raw and camera/camera_info) under it; docs/camera.md, "The mount file".
# Checked when read (src/raptor_viz/camera/mount.py, and urdf/raptor_data_checks.xacro):
# a missing key, an unknown one or a value that is no number stops with one line.
#
# parent: a link of the URDF; `vehicle` is the vehicle link when display.launch's
#   vehicle:= names one, else base_link (the vehicle link coincides with base_link:
#   urdf/vehicle.xacro hangs it there with the identity).
# xyz: metres; rpy: radians (roll, pitch, yaw about parent's fixed x, y, z: URDF).
#
# AN EXAMPLE, NOT A MEASUREMENT: the place of rviz/raptor.rviz's view "Operator (ROV
# camera)", the operator's usual view, behind and above the arm's base. That view is an
# rviz Orbit with focal point (1, 0, 0) m in base_link, distance 2.2 m, pitch 0.45 rad,
# yaw 3.14159 rad; rviz puts the eye at focal + distance (cos yaw cos pitch,
# sin yaw cos pitch, sin pitch) = (-0.981, 0.000, 0.957) m, looking at the focal point,
# i.e. pitched 0.45 rad down, yaw 0 (test/camera/test_mount.py recomputes it from the
# .rviz file). Measure your camera's place (docs/camera.md), or let the alignment
# command find it from views of the jaws ("Aligning the camera"), and write it here or
# in a file of your own (camera_mount:=/path/to/file.yaml).
camera:
  parent: vehicle
  xyz: [-0.981, 0.0, 0.957]
  rpy: [0.0, 0.45, 0.0]
  source: "example: rviz/raptor.rviz view 'Operator (ROV camera)' (Orbit: focal point (1, 0, 0) m, distance 2.2 m, pitch 0.45 rad, yaw 3.14159 rad in base_link); not measured on a vehicle"

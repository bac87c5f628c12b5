# AN EXAMPLE: the calibration of the synthetic test camera, not of a real one.
# A distortion-free pinhole camera of 320 x 240 pixels (the size of the tests' videos)
# whose vertical angle of view is that of rviz/raptor.rviz's view "Operator (ROV
# camera)", Field of View 0.9 rad: fy = (240 / 2) / tan(0.9 / 2) = 248.4189 pixels;
# square pixels (fx = fy); the principal point at the image centre, (320 - 1) / 2 and
# (240 - 1) / 2 (pixel centres at whole numbers, as OpenCV and ROS count them).
# The format is camera_calibration_parsers' YAML, what cameracalibrator.py writes
# (docs/camera.md, "Calibrating the camera"): use it with
#   camera_info_url:=file://$(rospack find raptor_viz)/config/camera/synthetic_camera_calibration.yaml
# only with a video of that camera, never with the pilot camera.
image_width: 320
image_height: 240
camera_name: synthetic_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [248.4189, 0.0, 159.5, 0.0, 248.4189, 119.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [248.4189, 0.0, 159.5, 0.0, 0.0, 248.4189, 119.5, 0.0, 0.0, 0.0, 1.0, 0.0]

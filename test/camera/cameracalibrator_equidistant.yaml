# Written by camera_calibration's own formatter (Calibrator.lryaml of Debian's
# python3-camera-calibration 1.17.0, what cameracalibrator.py commits), camera model equidistant,
# with made-up numbers of a real-looking lens: a fixture of test_camera_calibration.py.
image_width: 640
image_height: 480
camera_name: pilot_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [612.34567,   0.     , 318.7654 ,
           0.     , 610.98765, 242.3456 ,
           0.     ,   0.     ,   1.     ]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [0.010000, -0.002000, 0.000300, -0.000040]
rectification_matrix:
  rows: 3
  cols: 3
  data: [ 0.99995   , -0.00999983,  0.        ,
          0.00999983,  0.99995   ,  0.        ,
          0.        ,  0.        ,  1.        ]
projection_matrix:
  rows: 3
  cols: 4
  data: [580.1234,   0.    , 320.5   ,   0.    ,
           0.    , 590.4321, 240.25  ,   0.    ,
           0.    ,   0.    ,   1.    ,   0.    ]

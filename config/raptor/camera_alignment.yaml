# What raptor_align_camera (src/raptor_viz/camera/alignment.py) accepts as views of the
# jaw tip (tool0) for finding the camera's mount by solvePnP (docs/camera.md, "Aligning
# the camera"). Each number below is a refusal threshold: input beyond it is refused with
# one line, never solved and written.
camera_alignment:
  # solvePnP needs 4 points for a unique pose (3 give up to 4); with each click off by
  # about 1 px, 6 is the fewest at which one bad click still shows as a large residual
  # instead of being absorbed by the pose (6 points x 2 coordinates = 12 equations for 6
  # unknowns). 12 views spread over the picture reach the 2 mm / 0.2 deg of issue 12
  # (test/camera/test_alignment.py measures it).
  min_views: 6
  # The jaw-tip points' spread: singular values s1 >= s2 >= s3 of the centred points.
  # Points on one line (s2 / s1 near 0) leave the rotation about that line free.
  # 0.1: a 1 m sweep must leave the line by at least 10 cm.
  min_spread_ratio: 0.1
  # The same for the clicked pixels: points in a plane through the lens (or on one line)
  # fall on a line in the picture, and the depth along it is free. 0.1: a sweep across
  # the picture must also go at least a tenth as far up or down.
  min_image_spread_ratio: 0.1
  # Two views whose jaw tips are closer than this (mm) are the same view twice: a
  # duplicate only weights one point double. 10 mm is 2-3 px at 2 m with a 900 px lens,
  # beyond what one click can tell apart.
  min_distinct_mm: 10.0
  # What 1 px of click noise makes of the found pose (1 sigma, the solver's covariance),
  # beyond which the views are refused as too weak, whatever their shape: e.g. jaw tips
  # all within a few centimetres of each other far from the lens. 1 deg is 3.5 cm at the
  # jaws 2 m away, a visible miss; 25 mm is the same size. 12 views spread over the
  # picture give 2-4 mm and 0.1 deg (docs/camera.md, "How good it gets").
  max_uncertainty_mm: 25.0
  max_uncertainty_deg: 1.0

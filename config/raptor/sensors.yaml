# The joints' position sensors as the interface electronics report them. Read by the
# health checks (src/raptor_viz/link/health.py): the jump test allows for each sensor's
# resolution and noise, and the frozen test depends on what the sensor does at rest.
#
# Source: the thesis does not name the Raptor's sensors or their electronics. These are
# ESTIMATES until measured on the arm (docs/calibration.md: the zero-pose sample shows
# the noise and whether a joint at rest holds its value):
#   lsb        one step of the reading: rad (jaw: m). 12 bits over each joint's range
#              of motion (thesis Table 4.2), the resolution of a common ADC front end.
#   noise_lsb  the reading's noise, +- this many steps (1: an ADC's last bit).
#   at_rest    dithers: the reading changes from frame to frame even at rest (noise),
#              so a reading that stays bit-identical for frozen_after_s is frozen;
#              holds: a filtered sensor that keeps a bit-identical reading while the
#              joint is still, so only the master arm's command can tell a frozen
#              sensor (commanded to move, reading does not change) from a joint at rest.
#              holds is the default: it never calls a joint at rest frozen.
sensors:
  shoulder_azimuth:   {lsb: 0.00115, noise_lsb: 1, at_rest: holds}   # 270 deg / 4096
  shoulder_elevation: {lsb: 0.00051, noise_lsb: 1, at_rest: holds}   # 120 deg / 4096
  elbow_pivot:        {lsb: 0.00051, noise_lsb: 1, at_rest: holds}   # 120 deg / 4096
  wrist_pitch:        {lsb: 0.00085, noise_lsb: 1, at_rest: holds}   # 200 deg / 4096
  wrist_yaw:          {lsb: 0.00085, noise_lsb: 1, at_rest: holds}   # 200 deg / 4096
  wrist_rotate:       {lsb: 0.00145, noise_lsb: 1, at_rest: holds}   # 340 deg / 4096
  jaw:                {lsb: 0.0000244, noise_lsb: 1, at_rest: holds}  # 100 mm / 4096

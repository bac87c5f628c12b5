# Thresholds of the signal health checks (src/raptor_viz/link/health.py). Joint limits and
# velocity limits are not here: they come from joint_limits.yaml, like the URDF's.
health:
  # The link is stale after this many expected frame periods without a valid frame
  # (issue: "no valid frame for 3 periods"). The period is measured from the frames'
  # arrival, starting from nominal_rate_hz.
  stale_periods: 3
  # ... but never sooner than this: below it a non-realtime host's scheduling jitter, not
  # the arm, decides (3 periods are 30 ms at 100 Hz, 6 ms at 500 Hz).
  stale_min_s: 0.03          # s
  nominal_rate_hz: 100.0     # Hz: the thesis published at 100 Hz (Code 5.7)
  # A joint is frozen when its value stays bit-identical this long while another joint
  # moves (thesis 5.2.5: "if one of the states suddenly freezes ... lost its signal").
  frozen_after_s: 1.0        # s
  # Beyond a limit by more than this counts as out of limits (sensor noise at the stops).
  limit_tolerance_rad: 0.0087   # rad, 0.5 deg
  limit_tolerance_m: 0.001      # m, for the jaw
  # A step faster than jump_factor times the joint's velocity limit (joint_limits.yaml),
  # measured over device time, is an implausible jump.
  jump_factor: 2.0
  # A flag raised by a single event (a jump) stays up this long so that it can be seen.
  flag_hold_s: 2.0           # s

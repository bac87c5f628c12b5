# Thresholds of the signal health checks (src/raptor_viz/link/health.py). Joint limits and
# velocity limits are not here: they come from joint_limits.yaml, like the URDF's.
health:
  # The link is stale after this many expected frame periods without a valid frame
  # (issue: "no valid frame for 3 periods"). The period is measured from the frames'
  # arrival, starting from nominal_rate_hz.
  stale_periods: 3
  # ... but never sooner than this: below it a non-realtime host's scheduling, not the
  # arm, decides (3 periods are 30 ms at 100 Hz, 6 ms at 500 Hz). Measured: display.launch
  # with rviz rendering in software on 2 cores and another process busy, 4 minutes at 100
  # frames/s: gaps between poses p99.9 23 ms, max 53 ms, 4 over 30 ms (each a false
  # "stale" with the 30 ms floor used before), none over 80 ms. 80 ms is 1.5 times the
  # largest seen and still catches a 100 ms silence; at the arms' 1 rad/s velocity limit a
  # pose 80 ms old is at most 4.6 deg off.
  stale_min_s: 0.08          # s
  # ... nor sooner than this many times the link's normal gap between deliveries (the
  # 98th percentile of the last 512): a USB adapter or a serial-to-Ethernet converter
  # that hands over several frames at once leaves gaps of several periods (4 frames at
  # 100 frames/s: 40 ms) that are its rhythm, not a silence. With 1.5, the trust
  # harness's largest healthy gap reached 0.68 of the stale threshold in 10 minutes of
  # each of its 30 variants (docs/performance.md, "Trust harness").
  stale_delivery_factor: 1.5
  nominal_rate_hz: 100.0     # Hz: the thesis published at 100 Hz (Code 5.7)
  # A joint is frozen when its reading stays bit-identical this long (thesis 5.2.5: "if
  # one of the states suddenly freezes ... lost its signal"): at once for a sensor that
  # dithers at rest; for one that holds its reading at rest (sensors.yaml), only while the
  # master arm's command moved by more than command_move_lsb sensor steps in that time.
  frozen_after_s: 1.0        # s
  command_move_lsb: 20       # sensor steps (sensors.yaml lsb)
  # A command older than this no longer counts (the electronics stopped sending them).
  command_timeout_s: 0.5     # s
  # Beyond a limit by more than this counts as out of limits (sensor noise at the stops).
  limit_tolerance_rad: 0.0087   # rad, 0.5 deg
  limit_tolerance_m: 0.001      # m, for the jaw
  # A step larger than jump_factor times the joint's velocity limit (joint_limits.yaml)
  # times the device time between the frames, plus what the sensor's noise and
  # resolution can add ((2 noise_lsb + 1) lsb, sensors.yaml), is an implausible jump.
  jump_factor: 2.0
  # A flag raised by one frame (not a number, sensor fault, out of limits, jump) stays up
  # at least this long after that frame, so that every reader sees it.
  flag_hold_s: 2.0           # s

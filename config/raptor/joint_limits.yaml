# Joint limits of the Kraft Raptor FFM. Read by the URDF (urdf/raptor_macro.xacro), the
# health checks and the emulator: one source of truth.
# Units: positions of revolute joints in degrees (converted to radians where used),
# velocities in rad/s, efforts in N m; the jaw in metres, m/s and N.
#
# Position ranges: thesis Table 4.2 (range of motion) placed about the zero pose as in
# chapter 6 (6.1-6.5). Velocities: the data sheet gives a speed only for continuous wrist
# rotate (Table 4.2: 0-40 rpm). The others are ESTIMATES: the thesis's own URDF's 1.0
# rad/s (Code 5.1), kept as an upper bound for a hydraulic arm of this size. They bound
# the health checks' jump test (docs/health.md): a real arm that is slower makes that
# test less sensitive, never louder.
# Efforts: the data sheet gives 91 kg lift at full extension (thesis chapter 4); each
# pitch-type joint's effort is that load's weight times its lever arm at full horizontal
# reach (docs/kinematics.md, "Efforts"). They are estimates, not data-sheet values.
joint_limits:
  shoulder_azimuth:     # Table 4.2: 270 deg range; 6.1: -135..+135 deg
    lower_deg: -135.0
    upper_deg: 135.0
    velocity: 1.0       # estimate (Code 5.1)
    effort: 1330.0      # no gravity load on a vertical axis; bounded by the shoulder's
  shoulder_elevation:   # Table 4.2: 120 deg range; 6.2: -120..0 deg
    lower_deg: -120.0
    upper_deg: 0.0
    velocity: 1.0       # estimate (Code 5.1)
    effort: 1330.0      # 91 kg * 9.81 m/s^2 * 1.487 m
  elbow_pivot:          # Table 4.2: 120 deg range; 6.3: 0..120 deg
    lower_deg: 0.0
    upper_deg: 120.0
    velocity: 1.0       # estimate (Code 5.1)
    effort: 760.0       # 91 kg * 9.81 m/s^2 * 0.845 m
  wrist_pitch:          # Table 4.2: 200 deg range; 6.4: -100..+100 deg
    lower_deg: -100.0
    upper_deg: 100.0
    velocity: 1.0       # estimate (Code 5.1)
    effort: 430.0       # 91 kg * 9.81 m/s^2 * 0.481 m
  wrist_yaw:            # Table 4.2: 200 deg range; 6.5: -100..+100 deg
    lower_deg: -100.0
    upper_deg: 100.0
    velocity: 1.0       # estimate (Code 5.1)
    effort: 320.0       # 91 kg * 9.81 m/s^2 * 0.360 m
  wrist_rotate:         # Table 4.2: 340 deg range in slaved mode: -170..+170 deg
    lower_deg: -170.0
    upper_deg: 170.0
    velocity: 4.18879   # Table 4.2: continuous mode 40 rpm = 40 * 2 pi / 60 rad/s
    effort: 100.0       # estimate: no data; a load held off-axis by the jaws
  jaw:                  # Table 4.2: parallel-acting jaw opening 100 mm
    lower: 0.0          # m, jaws closed
    upper: 0.100        # m, jaws fully open (gap between the jaw faces)
    velocity: 0.1       # m/s, estimate: full opening in about 1 s
    effort: 2000.0      # N, estimate: no data in the thesis

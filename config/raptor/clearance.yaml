# Clearance of the measured pose (docs/clearance.md): thresholds of
# src/raptor_viz/clearance. Distances in metres between the bodies' collision geometry
# (convex hulls that hold every vertex of the visual meshes, so they are never closer
# than the meshes); a negative distance is an overlap.
clearance:
  # WARN below this distance from the vehicle or the seabed. Source: the fastest healthy motion of this package, an
  # operator's move at 0.5 rad/s (sim/motions.py OPERATOR_SPEED), carries the jaw tip,
  # at most 1.64 m from the shoulder (data sheet reach, thesis Figure 4.2), at
  # 0.5 * 1.64 = 0.82 m/s: 0.10 m is 0.12 s of that motion, the time for the display to
  # show the pose (one frame at 100 Hz is 0.01 s) and for an operator who is watching to
  # see it; less would warn after the contact. docs/clearance.md gives the false-alarm
  # rate of this value on the healthy motions.
  warn_distance_m: 0.10
  # WARN below this distance between two links of the arm. Much smaller: the arm folds
  # compactly, so its links pass close to each other in healthy motions (hulls of the
  # generated meshes: 24 mm between upper arm and wrist yaw at the zero pose, 1.5 mm
  # between forearm and wrist yaw in the 6.4 wrist-pitch sweep with the elbow at 90 deg).
  # A larger value would warn on the arm's own rest pose and on the thesis's motions;
  # docs/clearance.md gives the false-alarm rate of this one. Self-contact is ERROR.
  self_warn_distance_m: 0.005
  # ERROR at or below this distance: the hulls touch or overlap. 0 by definition: the
  # hulls already hold the meshes, no margin is added on top.
  contact_distance_m: 0.0
  # The clearance node evaluates at most this many poses per second (issue 10: "at
  # least 100 poses/s"; the thesis published joint states at 100 Hz, Code 5.7).
  rate_hz: 100.0
  # Hulls: shells of one visual mesh closer than this are one part with one hull; parts
  # farther apart get a hull each, so that a hull never spans a gap another link could
  # pass through. 0.05 m is wider than the jaw's fingertip (20 mm, meshgen.py) and twice
  # the widest gap between the parts of any generated mesh (they all join).
  hull_part_gap_m: 0.05
  # Allowed-collision matrix (config/raptor/allowed_collisions.yaml): a pair is left
  # out as "never" only if no sample brought it closer than this; at least
  # warn_distance_m, so that an unchecked pair can never be one that should warn.
  never_margin_m: 0.20
  # The altimeter's range (sensor_msgs/Range) older than this (s since it arrived) is
  # dropped, and the seabed is not checked until a new one comes (raptor_clearance says
  # so on /diagnostics, WARN). Source: ROV altimeters ping at 1-10 Hz, so 2 s without a
  # range is many pings missed, not one late; and a vehicle that moves at only
  # warn_distance_m (0.10 m) per second has by then come 0.2 m nearer the seabed than the
  # last range says, twice the warning distance: an older seabed would be a wrong one.
  altimeter_timeout_s: 2.0

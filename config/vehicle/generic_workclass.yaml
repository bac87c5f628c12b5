# The vehicle around the arm: a generic work-class ROV front, as boxes and cylinders in
# the arm's mount frame base_link (REP-103: x forward, y left, z up; metres, radians;
# base_link's origin is the azimuth axis at the top of the arm's base, its flange's
# underside 0.15 m below). Checked when read by src/raptor_viz/model/validation.py
# (VEHICLE), which refuses a missing key, an unknown type, a NaN, a size <= 0, and a size
# or position beyond VEHICLE_EXTENT_M there with one line naming the key; display.launch
# checks the file before anything starts.
#
# AN EXAMPLE, TO BE MEASURED ON YOUR VEHICLE (docs/clearance.md, "Your vehicle"). The
# thesis's ROV, NTNU's Sperre SUB-fighter 30K, has no published dimensions that could be
# found, so none of these numbers is that vehicle's. They are a plausible work-class
# front (1.7 m wide and high, as work-class frames are), placed so that the arm's zero
# pose and the emulator's chapter-6 motion are free of it: the thesis's Code 5.7 swings
# the arm 135 deg back at full reach, to 0.95 m behind the base (measured on the hulls),
# so the frame's front face is 1.10 m behind the base and the arm sits on a tool porch
# ahead of it. On a vehicle whose frame is closer, that motion would hit it: which is
# what the clearance check is for.
#
# Each shape: type box (size: full x, y, z side lengths) or cylinder (radius, length
# along its own z); xyz, rpy: the shape's centre and orientation in base_link (URDF
# origin convention); source: where its numbers come from.
#
# altimeter (optional): where the vehicle's altimeter is, for raptor_clearance's seabed
# (docs/clearance.md, "The seabed"): offset_m, its height above base_link's origin (m;
# negative: below), and its source. The seabed is then range - offset_m below
# base_link. A file without it has no altimeter position: the node's
# ~altimeter_offset_m must then give one.
vehicle:
  name: generic work-class ROV front (example, to be measured)
  frame: base_link
  shapes:
    frame:
      type: box
      size: [2.50, 1.70, 1.70]
      xyz: [-2.35, 0.0, 0.25]     # front face x = -1.10, top z = 1.10, bottom z = -0.60
      rpy: [0.0, 0.0, 0.0]
      source: "example: work-class frame 2.5 x 1.7 x 1.7 m; front face 0.15 m behind the arm's farthest backward reach in chapter 6 (0.95 m)"
    skid:
      type: box
      size: [2.50, 1.70, 0.40]
      xyz: [-2.35, 0.0, -0.80]    # under the frame, to z = -1.00
      rpy: [0.0, 0.0, 0.0]
      source: "example: a 0.4 m tooling skid under the frame"
    porch:
      type: box
      size: [1.26, 0.40, 0.04]
      xyz: [-0.47, 0.0, -0.17]    # x -1.10 .. 0.16, top z = -0.15 (under the base's flange)
      rpy: [0.0, 0.0, 0.0]
      source: "example: the tool porch the arm's base is bolted to, from the frame to 0.02 m past the base's 0.28 m flange"
    pilot_camera:
      type: cylinder
      radius: 0.07
      length: 0.25
      xyz: [-0.55, 0.0, 0.75]     # looking forward (its axis along x), over the arm
      rpy: [0.0, 1.5708, 0.0]
      source: "example: pan-and-tilt pilot camera on a mast above the porch, where rviz's 'Operator (ROV camera)' view looks from"
    light_port:
      type: cylinder
      radius: 0.05
      length: 0.15
      xyz: [-1.03, 0.70, 0.90]    # on the frame's front face, top port corner
      rpy: [0.0, 1.5708, 0.0]
      source: "example: a lamp on each top front corner of the frame"
    light_starboard:
      type: cylinder
      radius: 0.05
      length: 0.15
      xyz: [-1.03, -0.70, 0.90]
      rpy: [0.0, 1.5708, 0.0]
      source: "example: a lamp on each top front corner of the frame"
  altimeter:
    offset_m: -1.00
    source: "example: looking down from the skid's underside (z = -1.00 above), where work-class ROVs carry their altimeter, clear of the frame; measure it on yours"

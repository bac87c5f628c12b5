"""Generates the Raptor's visual meshes (meshes/visual/*.stl) and collision cylinders.

Why a generator: the manufacturer's CAD model is not redistributable, so the visual
meshes are built here from simple solids placed on the measured joint positions of
config/raptor/kinematics.yaml. The joint numbers are read from that file, never retyped;
only cosmetic sizes (radii, widths, plate thicknesses) are constants below.

Frames: every mesh is written like a CAD export of the assembly: CAD frame (x forward,
y up, z lateral to starboard), millimetres, global coordinates of the zero pose with the
jaws closed. The URDF places each mesh with the inverse of its link's zero-pose transform.

Each mesh is a union of closed shells (cylinders, frustums, boxes, convex prisms, tubes),
each watertight and outward oriented. Shells may overlap in space but never share an
edge, so every edge of a file belongs to exactly two triangles of one shell.

Output is deterministic (fixed header, rounded coordinates, no timestamps) so that
`make meshes-check` (python3 -m raptor_viz_dev.meshgen --check) can tell whether the
committed meshes are current.
"""
import argparse
import collections
import os
import sys

import numpy as np

from raptor_viz.model import data_files, kinematics

# ----------------------------------------------------------------------------------------
# Kinematic frame facts that kinematics.yaml does not spell out (the Raptor's axis layout,
# as in kinematics.py: azimuth vertical, pitch-type joints lateral, yaw forward, rotate down).
# ----------------------------------------------------------------------------------------
ARM_JOINTS = kinematics.ARM_JOINTS
UP = np.array([0.0, 1.0, 0.0])       # CAD y: azimuth axis direction
LATERAL = np.array([0.0, 0.0, 1.0])  # CAD z: shoulder, elbow and wrist-pitch axes
FORWARD = np.array([1.0, 0.0, 0.0])  # CAD x: wrist-yaw axis
DOWN = -UP                           # wrist-rotate axis and the tool direction

# ----------------------------------------------------------------------------------------
# Cosmetic sizes, millimetres. None of them moves a joint; they only shape the parts.
# ----------------------------------------------------------------------------------------
SEGMENTS_LARGE = 48    # drums and housings: smooth silhouettes at arm's-length viewing
SEGMENTS_MEDIUM = 40   # bosses, barrels, discs
SEGMENTS_SMALL = 32    # pins, rods, fittings, pipes
SEGMENTS_HOSE = 20     # thin hoses: round enough, and they are long (many rings)
SEGMENTS_HEX = 6       # a hexagonal prism is a bolt head or nut
HOSE_RING_SPACING = 8.0  # between a hose's cross-sections: smooth bends
HOSE_RINGS = (12, 60)  # fewest and most cross-sections of one hose
COORD_DECIMALS = 4     # rounding of written coordinates: the same bytes on any libm
EMBED = 1.0            # a part sinks this far into its support: no gap, no shared edge
HULL_MIN_EDGE = 0.5    # outline points closer than this are merged: no sliver triangles
LIP = 3.0              # step where a cover or cap meets its drum: reads as a separate part
BEAM_CHAMFER = 10.0    # bevel on the long edges of box beams: cast/welded look

BOLT_RADIUS = 8.0      # hex bolt head, half across corners
BOLT_HEIGHT = 6.0      # hex bolt head height
SCREW_RADIUS = 4.0     # cap screws on covers, rings and flanges
SCREW_HEIGHT = 4.0     # their head height
BOLT_EDGE_MARGIN = 7.0  # screw centres in from the edge of the plate they hold
NUT_OVERSIZE = 3.5     # a fitting's hex nut, radius beyond the fitting's tube
NUT_HEIGHT = 7.0       # its height
NUT_SETBACK = 2.0      # the fitting's tube shows this far beyond its nut
HOSE_SINK = 8.0        # a hose end disappears this far into what it feeds

# base_link: ROV mounting flange and azimuth actuator housing
BASE_FLANGE_HALF = 140.0        # half side of the square mounting flange
BASE_FLANGE_CORNER = 28.0       # corner radius of the flange
BASE_FLANGE_THICKNESS = 20.0    # flange plate thickness
BASE_HOUSING_HEIGHT = 130.0     # flange top to the azimuth origin
BASE_HOUSING_RADIUS = 95.0      # azimuth actuator housing
BASE_SLEW_RING_RADIUS = 102.0   # slew bearing ring at the top of the housing
BASE_SLEW_RING_HEIGHT = 14.0    # its height (top at the azimuth origin)
BASE_GUSSET_LENGTH = 38.0       # radial reach of the housing's stiffening gussets
BASE_GUSSET_HEIGHT = 70.0       # their height up the housing
BASE_GUSSET_THICKNESS = 12.0    # their plate thickness
BASE_BOLT_INSET = 24.0          # flange bolts: distance from the flange edge
BASE_RING_BOLT_CIRCLE = 113.0   # bolts round the housing's foot on the flange
BASE_RING_BOLT_COUNT = 16       # their count
BASE_MANIFOLD_DEPTH = 48.0      # hydraulic manifold block on the back of the housing (x)
BASE_MANIFOLD_HEIGHT = 70.0     # its height (y)
BASE_MANIFOLD_WIDTH = 100.0     # its width (z)
BASE_FITTING_RADIUS = 8.0       # hose fittings on the manifold
BASE_FITTING_LENGTH = 24.0      # their length out of the block
BASE_FITTING_PITCH = 32.0       # their spacing along z

# azimuth (link-2): turret with the shoulder clevis
TURRET_RING_RADIUS = 98.0       # lower slew ring on the base's ring
TURRET_RING_HEIGHT = 14.0       # its height
TURRET_RADIUS = 86.0            # turret drum
TURRET_HEIGHT = 112.0           # turret drum top above the azimuth origin
TURRET_CAP_HEIGHT = 12.0        # chamfered top cap of the drum
TURRET_CAP_RADIUS = 66.0        # its top radius
TURRET_BOLT_CIRCLE = 92.0       # slew ring bolts on the ring's exposed top
TURRET_BOLT_COUNT = 16          # their count
CLEVIS_THICKNESS = 22.0         # shoulder clevis cheek plates (z)
CLEVIS_BOSS_RADIUS = 60.0       # rounded cheek end around the shoulder pivot
CLEVIS_FOOT_BACK = -40.0        # cheek foot on the turret: rear end (x)
CLEVIS_FOOT_FRONT = 70.0        # cheek foot on the turret: front end (x)
CLEVIS_FOOT_BOTTOM = 40.0       # cheek foot bottom above the azimuth origin
JOINT_CLEARANCE = 3.0           # gap between a boss and the cheeks around it (z)
PIN_RADIUS = 28.0               # pivot pins through clevises
PIN_PROTRUSION = 4.0            # a pin's end stands this far out of its cap
PIN_CAP_RADIUS = 38.0           # pin retaining caps outside the cheeks
PIN_CAP_THICKNESS = 7.0         # their thickness
PIN_CAP_SCREWS = 4              # cap screws on each pin cap

# upper_arm (link-3): box beam with bosses and its hydraulic cylinder
UPPER_ARM_WIDTH = 80.0          # beam width (z)
UPPER_ARM_DEPTH_SHOULDER = 100.0  # beam depth (x) at the shoulder
UPPER_ARM_DEPTH_ELBOW = 76.0    # beam depth (x) at the elbow: tapered beam
UPPER_ARM_BOSS_LENGTH = 96.0    # bosses at both pivots (z)
UPPER_ARM_BOSS_RADIUS_SHOULDER = 52.0  # shoulder boss
UPPER_ARM_BOSS_RADIUS_ELBOW = 44.0     # elbow boss
ARM_CYL_OFFSET = 92.0           # hydraulic cylinder axis behind the beam axis (-x)
ARM_CYL_BARREL_RADIUS = 34.0    # cylinder barrel
ARM_CYL_ROD_RADIUS = 16.0       # piston rod
ARM_CYL_GLAND_RADIUS = 39.0     # gland nut at the barrel's rod end
ARM_CYL_GLAND_LENGTH = 22.0     # its length
ARM_CYL_GLAND_OVERHANG = 4.0    # the gland stands this far past the barrel's end
ARM_CYL_BARREL_SPAN = (0.10, 0.56)  # barrel along the beam, fractions of S..E
ARM_CYL_ROD_END = 0.86          # rod end (eye), fraction of S..E
ARM_CYL_BASE_SPAN = 0.06        # barrel base eye, fraction of S..E
ARM_CYL_EYE_RADIUS = 21.0       # rod and base eyes (z)
ARM_CYL_EYE_WIDTH = 44.0        # their width (z)
ARM_CYL_LUG_WIDTH = 30.0        # lugs tying the eyes to the beam (z)
ARM_CYL_LUG_DEPTH = 34.0        # their depth along the beam
ARM_PIPE_RADIUS = 6.0           # hard line along the barrel (+z side)
ARM_PIPE_GAP = 3.0              # between the hard line and the barrel
ARM_PIPE_PORT_INSET = 16.0      # hard line ports in from the barrel's base and gland
ARM_PIPE_FITTING_RADIUS = 9.0   # hex fittings joining the hard line to its ports
ARM_HOSE_RADIUS = 7.5           # hoses along the beam's side
ARM_HOSE_SPACING = 20.0         # spacing of the two hoses (in the arm's plane)
ARM_HOSE_SPAN = (0.14, 0.80)    # hose run along the beam, fractions of S..E
ARM_HOSE_BULGE = 14.0           # how far the hoses sag away from the beam between clamps
CLAMP_THICKNESS = 12.0          # hose clamps (along the beam)
CLAMP_WALL = 3.0                # clamp material round a hose
ARM_COVER_SPAN = (0.25, 0.75)   # inspection cover on the beam's -z side, fractions of S..E
ARM_COVER_INSET = 14.0          # cover inset from the beam's front and back faces
ARM_COVER_THICKNESS = 4.0       # cover plate thickness
ARM_COVER_SCREWS = 4            # cover screws along each long edge

# forearm (link-8): fork round the elbow, box beam to the wrist, elbow actuator drum
FOREARM_CHEEK_THICKNESS = 18.0  # fork cheeks either side of the upper arm (z)
FOREARM_CHEEK_RADIUS = 58.0     # cheek end round the elbow pivot
FOREARM_CHEEK_TAIL_RADIUS = 34.0  # cheek end where it joins the beam
FOREARM_FORK_END = 0.56         # cheeks reach this fraction of E..W
FOREARM_BEAM_START = 0.45       # single beam starts here: ~20 mm clear of the upper arm
FOREARM_DEPTH = 56.0            # beam depth (normal to the beam, in the arm's plane)
FOREARM_WIDTH_WRIST = 72.0      # beam width (z) at the wrist: tapered from the fork
FOREARM_BOSS_RADIUS = 38.0      # boss at the wrist pivot
FOREARM_BOSS_LENGTH = 80.0      # its length (z)
ELBOW_DRUM_RADIUS = 60.0        # rotary elbow actuator drum outside the fork (+z)
ELBOW_DRUM_LENGTH = 52.0        # its length (z)
ELBOW_COVER_LENGTH = 9.0        # chamfered end cover on the drum
ELBOW_COVER_RADIUS = 50.0       # its outer-face radius
ELBOW_BOLT_COUNT = 8            # cover bolts
FOREARM_HOSE_RADIUS = 7.0       # hoses along the forearm's side
FOREARM_HOSE_SPAN = (0.22, 0.86)  # their run, fractions of E..W

# wrist_pitch (link-9): pitch actuator drum and the yoke holding the yaw joint
PITCH_DRUM_RADIUS = 48.0        # pitch actuator drum around W
PITCH_DRUM_LENGTH = 136.0       # its length (z)
PITCH_COVER_LENGTH = 6.0        # chamfered covers on both drum ends
PITCH_COVER_RADIUS = 40.0       # their outer-face radius
PITCH_COVER_SCREWS = 6          # cap screws on each cover
PITCH_BODY_HALF_DEPTH = 38.0    # body from the drum down to the yoke, half depth (x)
PITCH_BODY_HALF_WIDTH = 44.0    # its half width (z)
YOKE_THICKNESS = 14.0           # yoke cheeks either side of the yaw housing (x)
YOKE_RADIUS = 47.0              # rounded yoke cheek end around the yaw axis
YOKE_GAP = 2.0                  # clearance between the yaw housing and the yoke
YOKE_OVERLAP = 12.0             # the cheeks reach this far up into the body

# wrist_yaw (link-10): yaw housing and the wrist-rotate actuator below it
YAW_HOUSING_RADIUS = 40.0       # yaw actuator housing around the yaw axis (x)
YAW_HOUSING_HALF_LENGTH = 50.0  # its half length (x)
YAW_PIN_RADIUS = 22.0           # yaw pin through the yoke
ROTATE_RADIUS = 36.0            # wrist-rotate actuator body
ROTATE_LENGTH = 150.0           # yaw axis to the rotate actuator's output face
ROTATE_FLANGE_RADIUS = 46.0     # output-end flange of the rotate actuator
ROTATE_FLANGE_THICKNESS = 10.0  # its thickness
ROTATE_FLANGE_SCREWS = 8        # cap screws on the flange
ROTATE_SEAL_RING_RADIUS = 39.0  # seal ring round the actuator body
ROTATE_SEAL_RING_LENGTH = 6.0   # its length
ROTATE_SEAL_RING_DROP = 18.0    # its gap below the yaw housing
ROTATE_PORT_RADIUS = 7.0        # hydraulic ports on the actuator (+x)
ROTATE_PORT_LENGTH = 21.0       # their length out of the body
ROTATE_PORT_DEPTH = 0.62        # ports below the yaw axis, fraction of ROTATE_LENGTH
ROTATE_PORT_SPACING = 32.0      # the two ports side by side (z)
WRIST_HOSE_RADIUS = 6.0         # hoses from the ports up into the yaw housing
WRIST_HOSE_RUN = 24.0           # they leave the port straight for this far
WRIST_HOSE_BEND = (46.0, 22.0)  # bend point: forward of the axis (x), below the housing (y)
WRIST_HOSE_ENTRY = 20.0         # they enter the housing's underside this far forward

# gripper (link-11-12): rotate output disc, jaw carrier (palm), guide rods, jaw cylinder
OUTPUT_DISC_RADIUS = 42.0       # rotate output disc
OUTPUT_DISC_THICKNESS = 16.0    # its thickness
PALM_HALF_DEPTH = 44.0          # jaw carrier half depth (x)
PALM_HALF_WIDTH = 100.0         # jaw carrier half width (z): room for 100 mm of opening
PALM_HEIGHT = 40.0              # jaw carrier height (y)
PALM_END_PLATE = 8.0            # end plates of the carrier (z)
GUIDE_ROD_RADIUS = 8.0          # jaw guide rods along z
GUIDE_ROD_X = 24.0              # their distance from the rotate axis (x)
GUIDE_ROD_OVERHANG = 14.0       # how far they stick out past the end plates
JAW_CYL_RADIUS = 14.0           # jaw cylinder on the front of the carrier (along z)
JAW_CYL_HALF_LENGTH = 80.0      # its half length
JAW_CYL_GLAND_RADIUS = 9.0      # its end glands
JAW_CYL_GLAND_LENGTH = 10.0     # their length
JAW_HOSE_RADIUS = 5.5           # hoses from the jaw cylinder's ends to the rotate output
JAW_HOSE_PORT_INSET = 12.0      # their ports, in from the cylinder's ends
JAW_HOSE_RISE = 24.0            # they leave the cylinder straight up for this far
JAW_HOSE_BEND = (8.0, 40.0)     # bend point: beyond the disc's rim (x), off the axis (z)
JAW_HOSE_ENTRY = 16.0           # they enter the output disc this far either side (z)

# jaws (jaw-11, jaw-12), closed: sliders in the carrier, finger plates, serrated pads
JAW_SLIDER_HALF_DEPTH = 36.0    # slider under the carrier, half depth (x)
JAW_SLIDER_HEIGHT = 24.0        # its height (y)
JAW_SLIDER_INSET = 10.0         # how far the slider reaches up into the carrier
JAW_SLIDER_GAP = 2.0            # half gap between the closed sliders (z)
JAW_SLIDER_WIDTH = 38.0         # slider width (z)
JAW_FINGER_HALF_WIDTH = 30.0    # finger plate half width (x)
JAW_FINGER_OVERLAP = 6.0        # the finger reaches this far up into its slider
JAW_FACE_RECESS = 4.0           # finger face behind the closing plane: the teeth fill it
JAW_FINGER_THICKNESS = 20.0     # finger plate thickness (z)
JAW_TIP_CHAMFER = 40.0          # length of the tapered fingertip
JAW_TIP_THICKNESS = 10.0        # finger thickness at the very tip
JAW_TOOTH_PITCH = 7.0           # serration pitch (y)
JAW_TOOTH_COUNT = 10            # serrations, from near the tip up
JAW_TOOTH_START = 3.0           # lowest serration above the tip
JAW_TOOTH_HALF_WIDTH = 28.0     # serration length (x), inside the finger's width
JAW_TOOTH_GAP = 0.6             # flat between neighbouring serrations (y)
JAW_BOLT_DROP = 18.0            # finger bolts, below the slider

Shell = collections.namedtuple("Shell", "vertices faces")
Shell.__doc__ = """One closed, outward-oriented triangle mesh: vertices (N, 3) float mm,
faces (M, 3) int, counter-clockwise seen from outside."""


# ----------------------------------------------------------------------------------------
# Geometry from kinematics.yaml
# ----------------------------------------------------------------------------------------
def joint_positions(geometry):
    """Global CAD positions (mm, zero pose) of each joint: running sums of the offsets."""
    offsets = geometry["joint_offsets_mm"]
    positions, current = {}, np.zeros(3)
    for name in ARM_JOINTS:
        current = current + np.asarray(offsets[name], dtype=float)
        positions[name] = current
    return positions


class Layout:
    """The zero-pose points every part is built on, plus the levels derived from them."""

    def __init__(self, geometry):
        pos = joint_positions(geometry)
        self.origin = pos["shoulder_azimuth"]
        self.shoulder = pos["shoulder_elevation"]
        self.elbow = pos["elbow_pivot"]
        self.pitch = pos["wrist_pitch"]
        self.yaw = pos["wrist_yaw"]
        self.rotate = pos["wrist_rotate"]
        self.tip = self.rotate + DOWN * float(geometry["tool_length_mm"])
        # The gripper stack hangs from the rotate axis; the fingers take what is left
        # of the tool length, so a new tool length keeps the jaw tips on tool0.
        self.rotate_bottom = self.rotate + DOWN * ROTATE_LENGTH
        self.palm_top = self.rotate_bottom + DOWN * (OUTPUT_DISC_THICKNESS - EMBED)
        self.palm_bottom = self.palm_top + DOWN * PALM_HEIGHT
        self.flange_top = self.origin + DOWN * BASE_HOUSING_HEIGHT
        self.pitch_body_bottom = self.yaw[1] + YAW_HOUSING_RADIUS + 2 * JOINT_CLEARANCE
        if self.palm_bottom[1] - self.tip[1] < JAW_TIP_CHAMFER + 2 * JAW_SLIDER_HEIGHT:
            raise ValueError("tool_length_mm too short for the gripper's parts")


def _along(start, end, fraction):
    return start + fraction * (end - start)


# ----------------------------------------------------------------------------------------
# Primitives: each returns one closed shell, outward oriented
# ----------------------------------------------------------------------------------------
def _unit(vector):
    vector = np.asarray(vector, dtype=float)
    return vector / np.linalg.norm(vector)


def _perpendicular(axis):
    """A unit vector normal to axis; deterministic, from the least aligned base axis."""
    reference = np.eye(3)[int(np.argmin(np.abs(axis)))]
    return _unit(np.cross(axis, reference))


def _socket_depth(host_radius, radius):
    """Where a cylinder of `radius` poking radially out of a cylinder of `host_radius`
    must start (from the host's axis) so that no gap shows at its rim."""
    return np.sqrt(host_radius ** 2 - radius ** 2) - EMBED


def signed_volume(vertices, faces):
    """Enclosed volume, positive when the faces wind counter-clockwise seen from outside."""
    corners = vertices[faces] - vertices.mean(axis=0)
    return float(np.einsum("ij,ij->i", corners[:, 0],
                           np.cross(corners[:, 1], corners[:, 2])).sum() / 6.0)


def _shell(vertices, faces):
    """Builders need not track handedness: the winding is fixed here from the volume."""
    vertices = np.asarray(vertices, dtype=float)
    faces = np.asarray(faces, dtype=np.int64)
    if signed_volume(vertices, faces) < 0.0:
        faces = faces[:, ::-1]
    return Shell(vertices, faces)


def _ring_faces(first, second, count):
    """Quads between two closed rings of `count` vertices, as two triangles each."""
    i = np.arange(count)
    j = (i + 1) % count
    return np.concatenate([np.stack([first + i, first + j, second + j], axis=1),
                           np.stack([first + i, second + j, second + i], axis=1)])


def _fan_faces(centre, first, count, reverse=False):
    """A cap: triangles from a centre vertex to a closed ring (no thin slivers)."""
    i = np.arange(count)
    j = (i + 1) % count
    tris = np.stack([np.full(count, centre), first + i, first + j], axis=1)
    return tris[:, ::-1] if reverse else tris


def _rings_shell(rings):
    """A closed shell through a sequence of rings, each (count, 3), capped at both ends."""
    count = len(rings[0])
    vertices = np.concatenate(list(rings) + [rings[0].mean(axis=0)[None],
                                             rings[-1].mean(axis=0)[None]])
    faces = [_ring_faces(k * count, (k + 1) * count, count) for k in range(len(rings) - 1)]
    start_cap, end_cap = len(rings) * count, len(rings) * count + 1
    faces.append(_fan_faces(start_cap, 0, count, reverse=True))
    faces.append(_fan_faces(end_cap, (len(rings) - 1) * count, count))
    return _shell(vertices, np.concatenate(faces))


def _circle(centre, axis, radius, segments, phase=0.0):
    axis = _unit(axis)
    u = _perpendicular(axis)
    v = np.cross(axis, u)
    angles = phase + 2.0 * np.pi * np.arange(segments) / segments
    return (np.asarray(centre, dtype=float) + radius * np.cos(angles)[:, None] * u
            + radius * np.sin(angles)[:, None] * v)


def frustum(p0, p1, r0, r1, segments=SEGMENTS_MEDIUM, phase=0.0):
    """A capped cone frustum from p0 (radius r0) to p1 (radius r1)."""
    axis = np.asarray(p1, dtype=float) - np.asarray(p0, dtype=float)
    return _rings_shell([_circle(p0, axis, r0, segments, phase),
                         _circle(p1, axis, r1, segments, phase)])


def cylinder(p0, p1, radius, segments=SEGMENTS_MEDIUM, phase=0.0):
    """A capped cylinder with axis segment p0..p1."""
    return frustum(p0, p1, radius, radius, segments, phase)


def hex_bolt(base, axis, radius=BOLT_RADIUS, height=BOLT_HEIGHT):
    """A hex head standing on a surface at `base`, sunk slightly into it."""
    axis = _unit(axis)
    return cylinder(base - EMBED * axis, base + height * axis, radius, SEGMENTS_HEX,
                    phase=np.pi / 6.0)


def bolt_circle(centre, axis, circle_radius, count, radius=SCREW_RADIUS,
                height=SCREW_HEIGHT, phase=0.0):
    """`count` bolt heads evenly round a circle on a face whose outward normal is axis."""
    axis = _unit(axis)
    spots = _circle(centre, axis, circle_radius, count, phase)
    return [hex_bolt(spot, axis, radius, height) for spot in spots]


def fitting(base, axis, radius, length):
    """A hydraulic fitting: a tube from `base` out along axis, with a hex nut near its
    end. Returns (shells, end point) so that a hose can be attached at the end."""
    axis = _unit(axis)
    end = base + axis * length
    nut_base = end - axis * (NUT_SETBACK + NUT_HEIGHT)
    return ([cylinder(base - axis * EMBED, end, radius, SEGMENTS_SMALL),
             hex_bolt(nut_base, axis, radius + NUT_OVERSIZE, NUT_HEIGHT)], end)


def hexahedron(corners):
    """A convex solid from 8 corners: 0-3 one end, 4-7 the other, same winding order."""
    faces = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7],
                      [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5],
                      [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
    return _shell(corners, faces)


def box(lo, hi):
    """An axis-aligned box between corners lo and hi."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    corners = [[x0, y0, z0], [x1, y0, z0], [x1, y1, z0], [x0, y1, z0],
               [x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]]
    return hexahedron(np.array(corners, dtype=float))


def beam(p0, p1, width0, depth0, width1=None, depth1=None, lateral=LATERAL, chamfer=0.0):
    """A (tapered) rectangular beam on the segment p0..p1; width is along `lateral`.
    With a chamfer its section is an octagon: the long edges are bevelled."""
    width1 = width0 if width1 is None else width1
    depth1 = depth0 if depth1 is None else depth1
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    axis = _unit(p1 - p0)
    side = _unit(lateral - np.dot(lateral, axis) * axis)
    normal = np.cross(axis, side)

    def end(point, width, depth):
        w, d, c = 0.5 * width, 0.5 * depth, chamfer
        if c <= 0.0:
            corners = [(-w, -d), (w, -d), (w, d), (-w, d)]
        else:
            corners = [(-w + c, -d), (w - c, -d), (w, -d + c), (w, d - c),
                       (w - c, d), (-w + c, d), (-w, d - c), (-w, -d + c)]
        return np.array([point + a * side + b * normal for a, b in corners])

    ends = [end(p0, width0, depth0), end(p1, width1, depth1)]
    return hexahedron(np.concatenate(ends)) if chamfer <= 0.0 else _rings_shell(ends)


def convex_hull_2d(points):
    """Counter-clockwise strict convex hull (Andrew's monotone chain), near-duplicates
    merged so that no side is a sliver."""
    pts = sorted(set(map(tuple, np.round(np.asarray(points, dtype=float), 9))))

    def turn(o, a, b):  # z of (a - o) x (b - o): > 0 for a left turn
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2 and turn(chain[-2], chain[-1], p) <= 1e-9:
                chain.pop()
            chain.append(p)
        return chain[:-1]

    hull = half(pts) + half(pts[::-1])
    merged = [hull[0]]
    for p in hull[1:]:
        if np.hypot(p[0] - merged[-1][0], p[1] - merged[-1][1]) >= HULL_MIN_EDGE:
            merged.append(p)
    if np.hypot(merged[-1][0] - merged[0][0], merged[-1][1] - merged[0][1]) < HULL_MIN_EDGE:
        merged.pop()
    return np.array(merged)


def circle_2d(centre, radius, segments=SEGMENTS_LARGE):
    angles = 2.0 * np.pi * np.arange(segments) / segments
    return np.stack([centre[0] + radius * np.cos(angles),
                     centre[1] + radius * np.sin(angles)], axis=1)


def convex_prism(points_2d, u, v, t0, t1):
    """The convex hull of 2-D points (coordinates along u and v, through the CAD origin),
    extruded along u x v from t0 to t1: plates with rounded ends, gussets, teeth."""
    u, v = _unit(u), _unit(v)
    n = np.cross(u, v)
    outline = convex_hull_2d(points_2d)
    flat = outline[:, :1] * u + outline[:, 1:] * v
    return _rings_shell([flat + t0 * n, flat + t1 * n])


def _bezier(points, samples):
    """Points on the Bezier curve with the given control points (de Casteljau)."""
    t = np.linspace(0.0, 1.0, samples)[:, None, None]
    ctrl = np.asarray(points, dtype=float)[None]
    while ctrl.shape[1] > 1:
        ctrl = (1.0 - t) * ctrl[:, :-1] + t * ctrl[:, 1:]
    return ctrl[:, 0]


def tube(path, radius, segments=SEGMENTS_HOSE):
    """A capped tube swept along a polyline with rotation-minimising frames: hoses."""
    path = np.asarray(path, dtype=float)
    tangents = np.gradient(path, axis=0)
    tangents /= np.linalg.norm(tangents, axis=1, keepdims=True)
    u = _perpendicular(tangents[0])
    angles = 2.0 * np.pi * np.arange(segments) / segments
    rings = []
    for point, tangent in zip(path, tangents):
        u = _unit(u - np.dot(u, tangent) * tangent)  # carry the frame along: no twist
        v = np.cross(tangent, u)
        rings.append(point + radius * (np.cos(angles)[:, None] * u
                                       + np.sin(angles)[:, None] * v))
    return _rings_shell(rings)


def hose_along(controls, radius):
    """A hose following the Bezier curve of the control points, rings every few mm."""
    controls = np.asarray(controls, dtype=float)
    rough_length = np.linalg.norm(np.diff(controls, axis=0), axis=1).sum()
    rings = int(np.clip(round(rough_length / HOSE_RING_SPACING), *HOSE_RINGS))
    return tube(_bezier(controls, rings), radius)


def slack_hose(start, end, sag, radius):
    """A hose from start to end, bowed by the vector `sag` between them."""
    start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    middle = 0.5 * (start + end)
    return hose_along([start, start + 0.3 * (end - start) + sag, middle + 0.4 * sag,
                       end - 0.3 * (end - start) + sag, end], radius)


def _mirror_z(shell, plane_z):
    """The mirror image of a shell in the plane z = plane_z (the other jaw)."""
    vertices = shell.vertices.copy()
    vertices[:, 2] = 2.0 * plane_z - vertices[:, 2]
    return _shell(vertices, shell.faces)


# ----------------------------------------------------------------------------------------
# Parts, one function per link; each returns a list of shells
# ----------------------------------------------------------------------------------------
def _xy(point):
    return np.asarray(point[:2], dtype=float)


def base_shells(lay):
    """Square ROV mounting flange, azimuth actuator housing, gussets, manifold block."""
    top_y = lay.flange_top[1]
    inset = BASE_FLANGE_HALF - BASE_FLANGE_CORNER
    # Flange outline in (x, -z) so that u x v = +y and the plate extrudes upward.
    outline = np.concatenate([circle_2d((sx * inset, sz * inset), BASE_FLANGE_CORNER,
                                        SEGMENTS_SMALL) for sx in (-1, 1) for sz in (-1, 1)])
    shells = [convex_prism(outline, FORWARD, -LATERAL, top_y - BASE_FLANGE_THICKNESS, top_y)]
    ring_bottom = lay.origin + DOWN * BASE_SLEW_RING_HEIGHT
    shells.append(cylinder(lay.flange_top + DOWN * EMBED, ring_bottom + UP * EMBED,
                           BASE_HOUSING_RADIUS, SEGMENTS_LARGE))
    shells.append(cylinder(ring_bottom, lay.origin, BASE_SLEW_RING_RADIUS, SEGMENTS_LARGE))
    shells += _base_gussets(lay)
    shells += _base_bolts(lay)
    # Offset by half a pitch so that no bolt lands on a gusset (they sit on the diagonals).
    shells += bolt_circle(lay.flange_top, UP, BASE_RING_BOLT_CIRCLE, BASE_RING_BOLT_COUNT,
                          phase=np.pi / BASE_RING_BOLT_COUNT)
    shells += _base_manifold(lay)
    return shells


def _base_gussets(lay):
    """Triangular ribs on the flange diagonals, tying the housing to the flange."""
    r0 = BASE_HOUSING_RADIUS - EMBED
    y0 = lay.flange_top[1]
    profile = [(r0, y0 - EMBED), (r0 + BASE_GUSSET_LENGTH, y0 - EMBED),
               (r0, y0 + BASE_GUSSET_HEIGHT)]
    half = 0.5 * BASE_GUSSET_THICKNESS
    shells = []
    for k in range(4):
        angle = np.pi / 4.0 + k * np.pi / 2.0
        radial = np.array([np.cos(angle), 0.0, np.sin(angle)])
        shells.append(convex_prism(profile, radial, UP, -half, half))
    return shells


def _base_bolts(lay):
    """Eight hex bolts round the flange: corners and edge midpoints."""
    reach = BASE_FLANGE_HALF - BASE_BOLT_INSET
    spots = [(sx * reach, sz * reach) for sx in (-1, 0, 1) for sz in (-1, 0, 1)
             if (sx, sz) != (0, 0)]
    return [hex_bolt(np.array([x, lay.flange_top[1], z]), UP) for x, z in spots]


def _base_manifold(lay):
    """Valve manifold on the back of the housing with its hose fittings."""
    half_w = 0.5 * BASE_MANIFOLD_WIDTH
    back = -BASE_HOUSING_RADIUS - BASE_MANIFOLD_DEPTH
    # The block's inner face reaches the curved housing even at its corners.
    inner = -_socket_depth(BASE_HOUSING_RADIUS, half_w)
    y0 = lay.flange_top[1] + 0.5 * (BASE_HOUSING_HEIGHT - BASE_MANIFOLD_HEIGHT)
    shells = [box([back, y0, -half_w], [inner, y0 + BASE_MANIFOLD_HEIGHT, half_w])]
    y = y0 + 0.5 * BASE_MANIFOLD_HEIGHT
    for k in (-1, 0, 1):
        parts, _ = fitting(np.array([back, y, k * BASE_FITTING_PITCH]), -FORWARD,
                           BASE_FITTING_RADIUS, BASE_FITTING_LENGTH)
        shells += parts
    return shells


def turret_shells(lay):
    """Azimuth turret: slew ring, drum, chamfered cap, shoulder clevis and pin."""
    ring_top = lay.origin + UP * TURRET_RING_HEIGHT
    top = lay.origin + UP * TURRET_HEIGHT
    shells = [cylinder(lay.origin, ring_top, TURRET_RING_RADIUS, SEGMENTS_LARGE),
              cylinder(ring_top + DOWN * EMBED, top, TURRET_RADIUS, SEGMENTS_LARGE),
              frustum(top + DOWN * EMBED, top + UP * TURRET_CAP_HEIGHT, TURRET_RADIUS - LIP,
                      TURRET_CAP_RADIUS, SEGMENTS_LARGE)]
    shells += bolt_circle(ring_top, UP, TURRET_BOLT_CIRCLE, TURRET_BOLT_COUNT)
    inner = 0.5 * UPPER_ARM_BOSS_LENGTH + JOINT_CLEARANCE
    outer = inner + CLEVIS_THICKNESS
    foot = [(x, y) for x in (CLEVIS_FOOT_BACK, CLEVIS_FOOT_FRONT)
            for y in (CLEVIS_FOOT_BOTTOM, TURRET_HEIGHT)]
    outline = np.concatenate([circle_2d(_xy(lay.shoulder), CLEVIS_BOSS_RADIUS), foot])
    for sign in (-1, 1):
        shells.append(convex_prism(outline, FORWARD, UP, sign * inner, sign * outer))
    shells.append(_pin(lay.shoulder, outer))
    shells += _pin_cap(lay.shoulder, outer, -1) + _pin_cap(lay.shoulder, outer, +1)
    return shells


def _pin(centre, cheek_outer):
    """A pivot pin along z through a clevis whose cheeks' outer faces are at +-cheek_outer."""
    half = LATERAL * (cheek_outer + PIN_CAP_THICKNESS + PIN_PROTRUSION)
    return cylinder(centre - half, centre + half, PIN_RADIUS, SEGMENTS_SMALL)


def _pin_cap(centre, cheek_outer, sign):
    """A retaining cap on the cheek's outer face (side sign of z), with its cap screws."""
    face = centre + sign * LATERAL * (cheek_outer - EMBED)
    outer_face = face + sign * LATERAL * PIN_CAP_THICKNESS
    return [cylinder(face, outer_face, PIN_CAP_RADIUS, SEGMENTS_MEDIUM)] + bolt_circle(
        outer_face, sign * LATERAL, 0.5 * (PIN_RADIUS + PIN_CAP_RADIUS), PIN_CAP_SCREWS,
        phase=np.pi / 4.0)


def upper_arm_shells(lay):
    """Tapered box beam S..E with bosses, its hydraulic cylinder behind, hoses on the
    +z side and an inspection cover on the -z side."""
    s, e = lay.shoulder, lay.elbow
    half_boss = 0.5 * UPPER_ARM_BOSS_LENGTH * LATERAL
    shells = [beam(s, e, UPPER_ARM_WIDTH, UPPER_ARM_DEPTH_SHOULDER,
                   UPPER_ARM_WIDTH, UPPER_ARM_DEPTH_ELBOW, chamfer=BEAM_CHAMFER),
              cylinder(s - half_boss, s + half_boss, UPPER_ARM_BOSS_RADIUS_SHOULDER,
                       SEGMENTS_LARGE),
              cylinder(e - half_boss, e + half_boss, UPPER_ARM_BOSS_RADIUS_ELBOW,
                       SEGMENTS_LARGE)]
    shells += _arm_cylinder(lay)
    shells += _side_hoses(s, e, ARM_HOSE_SPAN, lambda fraction: 0.5 * UPPER_ARM_WIDTH,
                          ARM_HOSE_RADIUS)
    shells += _arm_cover(lay)
    return shells


def _upper_arm_depth(fraction):
    """The upper arm beam's depth at a fraction of S..E (it tapers)."""
    return UPPER_ARM_DEPTH_SHOULDER + fraction * (UPPER_ARM_DEPTH_ELBOW
                                                  - UPPER_ARM_DEPTH_SHOULDER)


def _arm_cover(lay):
    """A bolted inspection cover on the upper arm's -z face."""
    s, e = lay.shoulder, lay.elbow
    normal = np.cross(_unit(e - s), LATERAL)
    face = -0.5 * UPPER_ARM_WIDTH
    f0, f1 = ARM_COVER_SPAN

    def width(fraction):  # the cover's extent in the arm's plane
        return _upper_arm_depth(fraction) - 2.0 * ARM_COVER_INSET

    thickness = ARM_COVER_THICKNESS + EMBED
    centre_z = LATERAL * (face + EMBED - 0.5 * thickness)
    shells = [beam(_along(s, e, f0) + centre_z, _along(s, e, f1) + centre_z,
                   thickness, width(f0), thickness, width(f1))]
    for k in range(ARM_COVER_SCREWS):
        fraction = f0 + (k + 0.5) / ARM_COVER_SCREWS * (f1 - f0)
        for sign in (-1, 1):
            spot = _along(s, e, fraction) + LATERAL * (face - ARM_COVER_THICKNESS) \
                + sign * normal * (0.5 * width(fraction) - BOLT_EDGE_MARGIN)
            shells.append(hex_bolt(spot, -LATERAL, SCREW_RADIUS, SCREW_HEIGHT))
    return shells


def _behind(start, end):
    """Unit normal of the beam start..end in the arm's plane, pointing backwards (-x)."""
    normal = np.cross(LATERAL, _unit(end - start))
    return normal if normal[0] < 0 else -normal


def _arm_cylinder(lay):
    """The upper arm's hydraulic cylinder: barrel, gland, rod, eyes and lugs, hard line."""
    s, e = lay.shoulder, lay.elbow
    back = _behind(s, e) * ARM_CYL_OFFSET
    axis = _unit(e - s)
    barrel_lo, barrel_hi = (_along(s, e, f) + back for f in ARM_CYL_BARREL_SPAN)
    base_eye = _along(s, e, ARM_CYL_BASE_SPAN) + back
    rod_eye = _along(s, e, ARM_CYL_ROD_END) + back
    gland_lo = barrel_hi - axis * ARM_CYL_GLAND_LENGTH
    shells = [cylinder(barrel_lo, barrel_hi, ARM_CYL_BARREL_RADIUS, SEGMENTS_MEDIUM),
              cylinder(gland_lo, barrel_hi + axis * ARM_CYL_GLAND_OVERHANG,
                       ARM_CYL_GLAND_RADIUS, SEGMENTS_MEDIUM),
              cylinder(gland_lo, rod_eye, ARM_CYL_ROD_RADIUS, SEGMENTS_SMALL),
              frustum(barrel_lo + axis * EMBED, base_eye, ARM_CYL_BARREL_RADIUS - LIP,
                      ARM_CYL_EYE_RADIUS, SEGMENTS_MEDIUM)]
    half_eye = 0.5 * ARM_CYL_EYE_WIDTH * LATERAL
    for eye, fraction in ((base_eye, ARM_CYL_BASE_SPAN), (rod_eye, ARM_CYL_ROD_END)):
        shells.append(cylinder(eye - half_eye, eye + half_eye, ARM_CYL_EYE_RADIUS,
                               SEGMENTS_SMALL))
        shells.append(beam(eye, _along(s, e, fraction), ARM_CYL_LUG_WIDTH,
                           ARM_CYL_LUG_DEPTH))
    shells += _hard_line(barrel_lo + axis * ARM_PIPE_PORT_INSET,
                         gland_lo - axis * ARM_PIPE_PORT_INSET)
    return shells


def _hard_line(port_lo, port_hi):
    """A steel pipe along the barrel's +z side between two ports on the barrel."""
    offset = LATERAL * (ARM_CYL_BARREL_RADIUS + ARM_PIPE_GAP + ARM_PIPE_RADIUS)
    shells = [cylinder(port_lo + offset, port_hi + offset, ARM_PIPE_RADIUS, SEGMENTS_SMALL)]
    start = LATERAL * _socket_depth(ARM_CYL_BARREL_RADIUS, ARM_PIPE_FITTING_RADIUS)
    for port in (port_lo, port_hi):
        shells.append(cylinder(port + start, port + offset + LATERAL * ARM_PIPE_RADIUS,
                               ARM_PIPE_FITTING_RADIUS, SEGMENTS_HEX, phase=np.pi / 6.0))
    return shells


def _side_hoses(start, end, span, face_z, radius):
    """Two slack hoses along a beam's +z face, held by a clamp at each end.

    face_z(fraction) is the z of the face under the hoses there (tapered beams)."""
    axis = _unit(end - start)
    normal = np.cross(axis, LATERAL)
    shells = []
    for k, offset in enumerate((-0.5 * ARM_HOSE_SPACING, 0.5 * ARM_HOSE_SPACING)):
        ends = [_along(start, end, f) + normal * offset
                + LATERAL * (face_z(f) + radius - EMBED) for f in span]
        # Unequal sag: two hoses never hang exactly alike.
        shells.append(slack_hose(ends[0], ends[1],
                                 LATERAL * ARM_HOSE_BULGE * (1.0 + 0.3 * k), radius))
    height = 2.0 * (radius + CLAMP_WALL)
    across = ARM_HOSE_SPACING + height
    for fraction in span:
        centre = _along(start, end, fraction) \
            + LATERAL * (face_z(fraction) - EMBED + 0.5 * height)
        half = axis * 0.5 * CLAMP_THICKNESS
        shells.append(beam(centre - half, centre + half, height, across))
    return shells


def _forearm_face_z(fraction, cheek_outer):
    """z of the forearm's +z face: the cheek on the fork, then the tapering beam."""
    if fraction <= FOREARM_FORK_END:
        return cheek_outer
    start_half = cheek_outer - EMBED
    taper = (fraction - FOREARM_BEAM_START) / (1.0 - FOREARM_BEAM_START)
    return start_half + taper * (0.5 * FOREARM_WIDTH_WRIST - start_half)


def forearm_shells(lay):
    """Fork round the elbow, tapered box beam to the wrist, bosses, elbow actuator drum."""
    e, w = lay.elbow, lay.pitch
    inner = 0.5 * UPPER_ARM_BOSS_LENGTH + JOINT_CLEARANCE
    outer = inner + FOREARM_CHEEK_THICKNESS
    tail = _along(e, w, FOREARM_FORK_END)
    outline = np.concatenate([circle_2d(_xy(e), FOREARM_CHEEK_RADIUS),
                              circle_2d(_xy(tail), FOREARM_CHEEK_TAIL_RADIUS)])
    shells = [convex_prism(outline, FORWARD, UP, sign * inner, sign * outer)
              for sign in (-1, 1)]
    half_boss = 0.5 * FOREARM_BOSS_LENGTH * LATERAL
    # The beam starts as wide as the fork, sunk into both cheeks, and narrows to the wrist.
    shells += [beam(_along(e, w, FOREARM_BEAM_START), w, 2.0 * (outer - EMBED),
                    FOREARM_DEPTH, FOREARM_WIDTH_WRIST, FOREARM_DEPTH, chamfer=BEAM_CHAMFER),
               cylinder(w - half_boss, w + half_boss, FOREARM_BOSS_RADIUS, SEGMENTS_LARGE),
               _pin(e, outer)]
    shells += _pin_cap(e, outer, -1)  # on the +z side the actuator drum holds the pin
    shells += _elbow_drum(e, outer)
    shells += _side_hoses(e, w, FOREARM_HOSE_SPAN, lambda f: _forearm_face_z(f, outer),
                          FOREARM_HOSE_RADIUS)
    return shells


def _elbow_drum(e, cheek_outer):
    """Rotary elbow actuator on the +z cheek: drum, chamfered cover, cover bolts."""
    start = e + LATERAL * (cheek_outer - EMBED)
    end = start + LATERAL * ELBOW_DRUM_LENGTH
    cover = end + LATERAL * ELBOW_COVER_LENGTH
    return [cylinder(start, end, ELBOW_DRUM_RADIUS, SEGMENTS_LARGE),
            frustum(end - LATERAL * EMBED, cover, ELBOW_DRUM_RADIUS - LIP,
                    ELBOW_COVER_RADIUS, SEGMENTS_LARGE)] + bolt_circle(
        cover, LATERAL, ELBOW_COVER_RADIUS - BOLT_EDGE_MARGIN - LIP, ELBOW_BOLT_COUNT,
        BOLT_RADIUS - LIP, BOLT_HEIGHT, phase=np.pi / ELBOW_BOLT_COUNT)


def wrist_pitch_shells(lay):
    """Pitch actuator drum at W, body down to the yaw joint, yoke cheeks round it."""
    w, y = lay.pitch, lay.yaw
    half = 0.5 * PITCH_DRUM_LENGTH * LATERAL
    shells = [cylinder(w - half, w + half, PITCH_DRUM_RADIUS, SEGMENTS_LARGE)]
    for sign in (-1, 1):
        face = w + sign * (half - LATERAL * EMBED)
        cover = face + sign * LATERAL * (PITCH_COVER_LENGTH + EMBED)
        shells.append(frustum(face, cover, PITCH_DRUM_RADIUS - LIP, PITCH_COVER_RADIUS,
                              SEGMENTS_LARGE))
        shells += bolt_circle(cover, sign * LATERAL, PITCH_COVER_RADIUS - BOLT_EDGE_MARGIN,
                              PITCH_COVER_SCREWS)
    # The body's top is hidden inside the drum; its corners stay within the drum's radius.
    body_top = w[1] + 0.5 * PITCH_DRUM_RADIUS
    shells.append(box([y[0] - PITCH_BODY_HALF_DEPTH, lay.pitch_body_bottom,
                       y[2] - PITCH_BODY_HALF_WIDTH],
                      [y[0] + PITCH_BODY_HALF_DEPTH, body_top, y[2] + PITCH_BODY_HALF_WIDTH]))
    shells += _yaw_yoke(lay)
    return shells


def _yaw_yoke(lay):
    """Two cheeks normal to the yaw axis (x), rounded about it, hanging from the body."""
    y = lay.yaw
    inner = YAW_HOUSING_HALF_LENGTH + YOKE_GAP
    top = lay.pitch_body_bottom + YOKE_OVERLAP
    # Outline in (z, y) coordinates; u x v = z x y = -x, so t runs along -x.
    outline = np.concatenate([
        circle_2d((y[2], y[1]), YOKE_RADIUS),
        [(y[2] + sz * PITCH_BODY_HALF_WIDTH, top) for sz in (-1, 1)]])
    return [convex_prism(outline, LATERAL, UP, -(y[0] + sign * inner),
                         -(y[0] + sign * (inner + YOKE_THICKNESS))) for sign in (-1, 1)]


def wrist_yaw_shells(lay):
    """Yaw housing along x at Y with its pin, and the rotate actuator hanging below."""
    y = lay.yaw
    half = YAW_HOUSING_HALF_LENGTH * FORWARD
    pin = (YAW_HOUSING_HALF_LENGTH + YOKE_GAP + YOKE_THICKNESS + PIN_PROTRUSION) * FORWARD
    bottom = lay.rotate_bottom
    flange_top = bottom + UP * ROTATE_FLANGE_THICKNESS
    shells = [cylinder(y - half, y + half, YAW_HOUSING_RADIUS, SEGMENTS_LARGE),
              cylinder(y - pin, y + pin, YAW_PIN_RADIUS, SEGMENTS_SMALL),
              cylinder(y, flange_top + DOWN * EMBED, ROTATE_RADIUS, SEGMENTS_LARGE),
              cylinder(flange_top, bottom, ROTATE_FLANGE_RADIUS, SEGMENTS_LARGE)]
    shells += bolt_circle(flange_top, UP, 0.5 * (ROTATE_RADIUS + ROTATE_FLANGE_RADIUS),
                          ROTATE_FLANGE_SCREWS, phase=np.pi / ROTATE_FLANGE_SCREWS)
    seal = y + DOWN * (YAW_HOUSING_RADIUS + ROTATE_SEAL_RING_DROP)
    shells.append(cylinder(seal, seal + DOWN * ROTATE_SEAL_RING_LENGTH,
                           ROTATE_SEAL_RING_RADIUS, SEGMENTS_LARGE))
    for sz in (-0.5, 0.5):
        shells += _rotate_port_and_hose(y + LATERAL * sz * ROTATE_PORT_SPACING)
    return shells


def _rotate_port_and_hose(above):
    """A port on the rotate actuator's front, below the point `above` on the yaw axis,
    and its hose looping up into the yaw housing's underside. Where the hoses pass the
    yoke cheeks they stay outside the cheeks' radius, so yaw motion cannot drive them
    into the yoke."""
    port = above + DOWN * (ROTATE_PORT_DEPTH * ROTATE_LENGTH) \
        + FORWARD * _socket_depth(ROTATE_RADIUS, ROTATE_PORT_RADIUS)
    shells, end = fitting(port, FORWARD, ROTATE_PORT_RADIUS, ROTATE_PORT_LENGTH)
    bend_x, bend_drop = WRIST_HOSE_BEND
    bend = above + DOWN * (YAW_HOUSING_RADIUS + bend_drop) + FORWARD * bend_x
    into_housing = above + DOWN * (YAW_HOUSING_RADIUS - HOSE_SINK) \
        + FORWARD * WRIST_HOSE_ENTRY
    shells.append(hose_along([end - FORWARD * EMBED, end + FORWARD * WRIST_HOSE_RUN, bend,
                              into_housing], WRIST_HOSE_RADIUS))
    return shells


def gripper_shells(lay):
    """Rotate output disc, jaw carrier with end plates, guide rods and jaw cylinder."""
    x0, z0 = lay.rotate[0], lay.rotate[2]
    top, bottom = lay.palm_top[1], lay.palm_bottom[1]
    shells = [cylinder(lay.rotate_bottom, lay.palm_top + DOWN * EMBED, OUTPUT_DISC_RADIUS,
                       SEGMENTS_LARGE),
              box([x0 - PALM_HALF_DEPTH, bottom, z0 - PALM_HALF_WIDTH],
                  [x0 + PALM_HALF_DEPTH, top, z0 + PALM_HALF_WIDTH])]
    for sign in (-1, 1):
        # End plates a lip smaller than the carrier's ends: visible as separate plates.
        face = z0 + sign * (PALM_HALF_WIDTH - EMBED)
        shells.append(box([x0 - PALM_HALF_DEPTH + LIP, bottom + LIP,
                           min(face, face + sign * PALM_END_PLATE)],
                          [x0 + PALM_HALF_DEPTH - LIP, top - LIP,
                           max(face, face + sign * PALM_END_PLATE)]))
    rod_y = 0.5 * (top + bottom)
    reach = LATERAL * (PALM_HALF_WIDTH + PALM_END_PLATE + GUIDE_ROD_OVERHANG)
    for sx in (-1, 1):
        centre = np.array([x0 + sx * GUIDE_ROD_X, rod_y, z0])
        shells.append(cylinder(centre - reach, centre + reach, GUIDE_ROD_RADIUS,
                               SEGMENTS_SMALL))
    shells += _jaw_cylinder(lay, rod_y)
    return shells


def _jaw_cylinder(lay, y):
    """The jaw's hydraulic cylinder across the front of the carrier, its end glands and
    the two hoses feeding it through the rotate output (over the carrier's top)."""
    x0, z0 = lay.rotate[0], lay.rotate[2]
    centre = np.array([x0 + PALM_HALF_DEPTH + JAW_CYL_RADIUS - 2.0 * EMBED, y, z0])
    half = JAW_CYL_HALF_LENGTH * LATERAL
    shells = [cylinder(centre - half, centre + half, JAW_CYL_RADIUS, SEGMENTS_SMALL)]
    hose_y = lay.rotate_bottom[1] - 0.5 * OUTPUT_DISC_THICKNESS
    bend_x, bend_z = JAW_HOSE_BEND
    for sign in (-1, 1):
        end = centre + sign * half
        shells.append(cylinder(end - sign * LATERAL * EMBED,
                               end + sign * LATERAL * JAW_CYL_GLAND_LENGTH,
                               JAW_CYL_GLAND_RADIUS, SEGMENTS_SMALL))
        port = end - sign * LATERAL * JAW_HOSE_PORT_INSET + UP * (JAW_CYL_RADIUS - 2 * EMBED)
        bend = np.array([x0 + OUTPUT_DISC_RADIUS + bend_x, hose_y, z0 + sign * bend_z])
        into_disc = np.array([x0 + OUTPUT_DISC_RADIUS - HOSE_SINK, hose_y,
                              z0 + sign * JAW_HOSE_ENTRY])
        shells.append(hose_along([port, port + UP * JAW_HOSE_RISE, bend, into_disc],
                                 JAW_HOSE_RADIUS))
    return shells


def jaw_shells(lay, side):
    """One closed jaw: slider, finger plate with tapered tip, serrated pad, bolts.

    side = -1 builds jaw-11 (CAD -z of the rotate axis), +1 jaw-12. The jaw is built
    for side -1 and mirrored, so both jaws are the same part."""
    shells = _left_jaw(lay)
    return shells if side < 0 else [_mirror_z(s, lay.rotate[2]) for s in shells]


def _left_jaw(lay):
    """Jaw-11, closed: its serration tips lie in the plane z = rotate axis z."""
    x0, z0 = lay.rotate[0], lay.rotate[2]
    slider_top = lay.palm_bottom[1] + JAW_SLIDER_INSET
    slider_bottom = slider_top - JAW_SLIDER_HEIGHT
    shells = [box([x0 - JAW_SLIDER_HALF_DEPTH, slider_bottom,
                   z0 - JAW_SLIDER_GAP - JAW_SLIDER_WIDTH],
                  [x0 + JAW_SLIDER_HALF_DEPTH, slider_top, z0 - JAW_SLIDER_GAP])]
    inner = z0 - JAW_FACE_RECESS
    outer = inner - JAW_FINGER_THICKNESS
    tip = lay.tip[1]
    finger_top = slider_bottom + JAW_FINGER_OVERLAP
    # Side profile in (z, y); u x v = z x y = -x, so t runs along -x.
    profile = [(inner, finger_top), (outer, finger_top), (outer, tip + JAW_TIP_CHAMFER),
               (inner - JAW_TIP_THICKNESS, tip), (inner, tip)]
    shells.append(convex_prism(profile, LATERAL, UP, -(x0 + JAW_FINGER_HALF_WIDTH),
                               -(x0 - JAW_FINGER_HALF_WIDTH)))
    shells += _serrations(x0, z0, inner, tip)
    for sx in (-1, 1):
        spot = np.array([x0 + sx * 0.5 * JAW_FINGER_HALF_WIDTH, slider_bottom - JAW_BOLT_DROP,
                         outer])
        shells.append(hex_bolt(spot, -LATERAL))
    return shells


def _serrations(x0, z0, face_z, tip_y):
    """Triangular ridges along x on the finger's face, tips in the closing plane z0."""
    # Bases a little narrower than the pitch: neighbouring teeth must not share an edge.
    half_base = 0.5 * (JAW_TOOTH_PITCH - JAW_TOOTH_GAP)
    root = face_z - 0.5 * EMBED
    shells = []
    for k in range(JAW_TOOTH_COUNT):
        mid = tip_y + JAW_TOOTH_START + (k + 0.5) * JAW_TOOTH_PITCH
        tooth = [(root, mid - half_base), (root, mid + half_base), (z0, mid)]
        shells.append(convex_prism(tooth, LATERAL, UP, -(x0 + JAW_TOOTH_HALF_WIDTH),
                                   -(x0 - JAW_TOOTH_HALF_WIDTH)))
    return shells


#: file name, URDF link, builder(layout) -> shells
PARTS = (
    ("base.stl", "base_link", base_shells),
    ("link-2.stl", "azimuth", turret_shells),
    ("link-3.stl", "upper_arm", upper_arm_shells),
    ("link-8.stl", "forearm", forearm_shells),
    ("link-9.stl", "wrist_pitch", wrist_pitch_shells),
    ("link-10.stl", "wrist_yaw", wrist_yaw_shells),
    ("link-11-12.stl", "gripper", gripper_shells),
    ("jaw-11.stl", "jaw_left", lambda lay: jaw_shells(lay, -1)),
    ("jaw-12.stl", "jaw_right", lambda lay: jaw_shells(lay, +1)),
)


def build_meshes(geometry):
    """{file name: list of shells} for every visual mesh."""
    lay = Layout(geometry)
    return collections.OrderedDict((name, build(lay)) for name, _, build in PARTS)


# ----------------------------------------------------------------------------------------
# Binary STL
# ----------------------------------------------------------------------------------------
STL_RECORD = np.dtype([("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)),
                       ("attribute", "<u2")])


def triangles(shells):
    """(M, 3, 3) triangle corners of all shells, in shell order."""
    return np.concatenate([s.vertices[s.faces] for s in shells])


def stl_header(name):
    """Fixed 80-byte header. It must not start with 'solid', or readers take it for ASCII."""
    text = "raptor_viz meshgen %s: CAD frame, mm, zero pose" % name
    return text.encode("ascii").ljust(80, b" ")[:80]


def stl_bytes(shells, name):
    """The binary STL of the shells; normals computed from the stored float32 corners."""
    # Rounding absorbs last-bit differences between libm/numpy builds; adding 0.0 turns
    # -0.0 into 0.0, whose sign bit otherwise depends on those same last bits.
    corners = (np.round(triangles(shells), COORD_DECIMALS) + 0.0).astype("<f4")
    wide = corners.astype(np.float64)
    normals = np.cross(wide[:, 1] - wide[:, 0], wide[:, 2] - wide[:, 0])
    # Plain IEEE arithmetic on float32 inputs, no BLAS: the same result on every build.
    length = np.sqrt(normals[:, 0] ** 2 + normals[:, 1] ** 2 + normals[:, 2] ** 2)
    records = np.zeros(len(corners), dtype=STL_RECORD)
    records["normal"] = (normals / length[:, None] + 0.0).astype("<f4")
    records["vertices"] = corners
    return stl_header(name) + np.uint32(len(records)).astype("<u4").tobytes() \
        + records.tobytes()


# ----------------------------------------------------------------------------------------
# Collision cylinders: one per link, from the same constants as the meshes
# ----------------------------------------------------------------------------------------
def collision_cylinders(geometry):
    """{link: (p0, p1, radius)}: the axis segment and radius of a cylinder round the main
    body of each link (CAD global mm, zero pose, jaws closed). Details such as the
    hydraulic cylinder, hoses and bolts are left out on purpose."""
    lay = Layout(geometry)
    s, e, w, y = lay.shoulder, lay.elbow, lay.pitch, lay.yaw
    upper, forearm = _unit(e - s), _unit(w - e)
    fork_half_width = 0.5 * UPPER_ARM_BOSS_LENGTH + JOINT_CLEARANCE + FOREARM_CHEEK_THICKNESS
    cylinders = collections.OrderedDict([
        ("base_link", (lay.flange_top, lay.origin, BASE_SLEW_RING_RADIUS)),
        ("azimuth", (lay.origin, s, TURRET_RING_RADIUS)),
        ("upper_arm", (s - upper * UPPER_ARM_BOSS_RADIUS_SHOULDER,
                       e + upper * UPPER_ARM_BOSS_RADIUS_ELBOW,
                       UPPER_ARM_BOSS_RADIUS_SHOULDER)),
        ("forearm", (e - forearm * FOREARM_CHEEK_RADIUS, w + forearm * FOREARM_BOSS_RADIUS,
                     fork_half_width)),
        ("wrist_pitch", (np.array([y[0], w[1] + PITCH_DRUM_RADIUS, y[2]]),
                         y + DOWN * YOKE_RADIUS, 0.5 * PITCH_DRUM_LENGTH)),
        ("wrist_yaw", (y + UP * YAW_HOUSING_RADIUS, lay.rotate_bottom,
                       YAW_HOUSING_HALF_LENGTH)),
        ("gripper", (lay.rotate_bottom, lay.palm_bottom, PALM_HALF_WIDTH)),
    ])
    cylinders.update(_jaw_collision(lay))
    return cylinders


def _jaw_collision(lay):
    """Cylinders along each closed finger, from its slider's top to the tip."""
    axis_offset = JAW_FACE_RECESS + 0.5 * JAW_FINGER_THICKNESS
    radius = np.hypot(JAW_FINGER_HALF_WIDTH, 0.5 * JAW_FINGER_THICKNESS)
    top = lay.palm_bottom + UP * JAW_SLIDER_INSET
    return [(link, (top + LATERAL * sign * axis_offset, lay.tip + LATERAL * sign * axis_offset,
                    radius)) for link, sign in (("jaw_left", -1.0), ("jaw_right", 1.0))]


def _mm(value):
    text = "%.2f" % value
    return "0.00" if text == "-0.00" else text


def collision_yaml(geometry):
    """The text of config/raptor/collision.yaml."""
    lines = [
        "# Collision primitives of the Raptor, one cylinder per link. GENERATED by",
        "# make meshes (dev/raptor_viz_dev/meshgen.py) from",
        "# config/raptor/kinematics.yaml and the mesh constants: do not edit by hand.",
        "# Frame: CAD global (x forward, y up, z starboard), millimetres, arm at its zero",
        "# pose with the jaws closed, the same frame as the meshes in meshes/visual.",
        "# p0_mm -> p1_mm is the cylinder's axis segment; radius_mm its radius.",
        "# Simple primitives on purpose: they enclose the main body of each link, not every",
        "# detail, so that distance and collision checks stay cheap and predictable.",
        "collision:",
    ]
    for link, (p0, p1, radius) in collision_cylinders(geometry).items():
        lines.append("  %s: {p0_mm: [%s], p1_mm: [%s], radius_mm: %s}" % (
            link, ", ".join(map(_mm, p0)), ", ".join(map(_mm, p1)), _mm(radius)))
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------------
# Command line
# ----------------------------------------------------------------------------------------
def default_mesh_dir():
    return os.path.join(data_files.package_dir(), "meshes", "visual")


def generated_files(geometry, mesh_dir, collision_path):
    """{path: bytes} of everything the generator owns."""
    files = collections.OrderedDict()
    for name, shells in build_meshes(geometry).items():
        files[os.path.join(mesh_dir, name)] = stl_bytes(shells, name)
    files[collision_path] = collision_yaml(geometry).encode("utf-8")
    return files


def stale_files(files):
    """Paths whose file on disk is missing or differs from the generated bytes."""
    stale = []
    for path, data in files.items():
        try:
            with open(path, "rb") as stream:
                current = stream.read()
        except OSError:
            current = None
        if current != data:
            stale.append(path)
    return stale


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m raptor_viz_dev.meshgen",
        description="Generate the Raptor's visual meshes (binary STL, CAD frame, mm) and "
                    "collision cylinders from config/raptor/kinematics.yaml.")
    parser.add_argument("--out", default=default_mesh_dir(),
                        help="directory for the STL files (default: %(default)s)")
    parser.add_argument("--collision", default=data_files.config_path("collision.yaml"),
                        help="collision YAML to write (default: %(default)s)")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 naming the files that differ from "
                             "what would be generated")
    args = parser.parse_args(argv)
    files = generated_files(data_files.load_yaml("kinematics.yaml"), args.out, args.collision)
    if args.check:
        stale = stale_files(files)
        for path in stale:
            print("out of date: %s" % path, file=sys.stderr)
        if stale:
            print("run `make meshes` to regenerate", file=sys.stderr)
            return 1
        print("%d generated files up to date" % len(files))
        return 0
    os.makedirs(args.out, exist_ok=True)
    for path, data in files.items():
        with open(path, "wb") as stream:
            stream.write(data)
    print("wrote %d files" % len(files))
    return 0


if __name__ == "__main__":
    sys.exit(main())

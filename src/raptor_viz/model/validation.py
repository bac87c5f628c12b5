"""The schema of every data file of config/raptor and config/vehicle: keys, types,
units, ranges. The one place that says what a valid file is; loading a file
(data_files.load_yaml) checks it, and so do the builders that take a parsed document
(joints.from_documents, health.thresholds_from_yaml, ...), so a test can hand in a broken
copy. The clearance layer's files (clearance.yaml, allowed_collisions.yaml, the vehicles)
are checked here too: raptor_viz.clearance only turns a valid document into its objects.

validate(name, document, where, joints, model) raises one DataFileError (model/data_errors.py)
naming the file and the key path, e.g.

    config/raptor/serial.yaml: serial.baud is missing
    config/raptor/joint_limits.yaml: joint_limits.elbow_pivot.min_position must be below
        max_position (0.0), not 2.0943951023931953          (one line in fact)

The bounds are what the code needs to work at all (a rate of 0 divides by zero, a
negative backoff spins a core), not engineering judgement: that is in the files'
comments. xacro checks the model files (kinematics, joint_limits, collision) in
urdf/raptor_data_checks.xacro with the same wording.
"""
import collections
import math

from raptor_viz.model.schema import (Choice, Context, Flag, List, Named, Number, Optional,
                                     PerJoint, Section, Text, Variant)

#: Per URDF joint type: its SI unit, and the display units it may be shown in with the
#: factor from SI to each. Only these two kinds: the registry's joints are moved by
#: values; fixed and mimic joints are the URDF's business.
JOINT_KINDS = collections.OrderedDict([
    ("revolute", ("rad", collections.OrderedDict([("deg", 180.0 / math.pi), ("rad", 1.0)]))),
    ("prismatic", ("m", collections.OrderedDict([("mm", 1000.0), ("m", 1.0)]))),
])
#: The units of joint_limits.yaml's values, per joint kind (joint_limits_interface's:
#: SI, radians for revolute joints, metres for prismatic ones).
LIMIT_UNITS = {
    "revolute": {"position": "rad", "velocity": "rad/s", "acceleration": "rad/s^2",
                 "effort": "N m"},
    "prismatic": {"position": "m", "velocity": "m/s", "acceleration": "m/s^2",
                  "effort": "N"},
}

ROTATION_TOLERANCE = 1e-9


# --- joints.yaml ----------------------------------------------------------------------

def _display_unit_fits_type(entry, path, context):
    units = JOINT_KINDS[entry["type"]][1]
    if entry["display_unit"] not in units:
        context.fail(path + ["display_unit"], "must be one of %s for a %s joint, not %r"
                     % (", ".join(units), entry["type"], entry["display_unit"]))


def _names_unique(document, path, context):
    seen = {}
    for index, entry in enumerate(document["joints"]):
        if entry["name"] in seen:
            context.fail(["joints", index, "name"], "must differ from joints[%d].name, not %r"
                         % (seen[entry["name"]], entry["name"]))
        seen[entry["name"]] = index


JOINTS = Section([
    ("joints", List(Section([
        ("name", Text(identifier=True)),
        ("type", Choice(*JOINT_KINDS)),
        ("display_unit", Text()),
        ("display_name", Text()),
    ], rules=[_display_unit_fits_type]), what="joints")),
], rules=[_names_unique])


# --- joint_limits.yaml ------------------------------------------------------------------

#: joint_limits_interface's groups, in its order: each has_* flag and the values it
#: governs. A value is given exactly when its flag is true.
LIMIT_GROUPS = (
    ("has_position_limits", "position", ("min_position", "max_position")),
    ("has_velocity_limits", "velocity", ("max_velocity",)),
    ("has_acceleration_limits", "acceleration", ("max_acceleration",)),
    ("has_effort_limits", "effort", ("max_effort",)),
)
LIMIT_KEYS = tuple(key for flag, _, values in LIMIT_GROUPS for key in (flag,) + values)
#: Flags that must be true, and why.
LIMITS_NEEDED = {
    "has_velocity_limits": "a URDF joint needs max_velocity, and the health checks' jump "
                           "test uses it",
    "has_effort_limits": "a URDF joint needs max_effort",
}


class JointLimitsEntry(object):
    """One joint of joint_limits.yaml. Position limits may be left out (false) only for a
    revolute joint: it then turns without limits, a URDF `continuous` joint."""

    def __init__(self, kind):
        self.kind = kind

    def check(self, entry, path, context):
        if not isinstance(entry, dict):
            context.fail(path, "must be a mapping of keys, not %r" % (entry,))
        for key in entry:
            if key not in LIMIT_KEYS:
                context.fail(path + [key], "is not a known key (known: %s)"
                             % ", ".join(LIMIT_KEYS))
        for flag, quantity, values in LIMIT_GROUPS:
            if flag not in entry:
                context.fail(path + [flag], "is missing")
            Flag().check(entry[flag], path + [flag], context)
            if flag in LIMITS_NEEDED and not entry[flag]:
                context.fail(path + [flag], "must be true: %s" % LIMITS_NEEDED[flag])
            if flag == "has_position_limits" and not entry[flag] and self.kind != "revolute":
                context.fail(path + [flag], "must be true for a %s joint: only a revolute "
                                            "joint can turn without limits" % self.kind)
            unit = LIMIT_UNITS[self.kind][quantity]
            rule = Number(unit) if quantity == "position" else Number(unit, positive=True)
            for key in values:
                if not entry[flag]:
                    if key in entry:
                        context.fail(path + [key], "must not be given while %s is false"
                                     % flag)
                    continue
                if key not in entry:
                    context.fail(path + [key], "is missing")
                rule.check(entry[key], path + [key], context)
        if entry["has_position_limits"] and not entry["min_position"] < entry["max_position"]:
            context.fail(path + ["min_position"], "must be below max_position (%r), not %r"
                         % (entry["max_position"], entry["min_position"]))


JOINT_LIMITS = Section([("joint_limits", PerJoint(JointLimitsEntry))])


# --- kinematics.yaml --------------------------------------------------------------------

def _is_rotation(frame, path, context):
    m = frame["to_urdf"]
    orthonormal = all(abs(sum(m[i][k] * m[j][k] for k in range(3)) - (i == j))
                      <= ROTATION_TOLERANCE for i in range(3) for j in range(3))
    determinant = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                   - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                   + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    if not orthonormal or abs(determinant - 1.0) > ROTATION_TOLERANCE:
        context.fail(path + ["to_urdf"], "must be a rotation matrix (orthonormal rows, "
                                         "determinant +1), not %r" % (m,))


def _vector_mm():
    return List(Number("mm"), 3, "numbers")


KINEMATICS = Section([
    ("cad_frame", Section([
        ("unit_m", Number("m", positive=True)),
        ("to_urdf", List(List(Number(), 3, "numbers"), 3, "rows")),
    ], rules=[_is_rotation])),
    ("joint_offsets_mm", PerJoint(lambda kind: _vector_mm(), kind="revolute")),
    ("tool_length_mm", Number("mm", positive=True)),
])


# --- collision.yaml ---------------------------------------------------------------------

def _has_an_axis(shape, path, context):
    if list(shape["p0_mm"]) == list(shape["p1_mm"]):
        context.fail(path + ["p1_mm"], "must differ from p0_mm: a cylinder needs an axis")


COLLISION = Section([
    ("collision", Named(Section([
        ("p0_mm", _vector_mm()),
        ("p1_mm", _vector_mm()),
        ("radius_mm", Number("mm", positive=True)),
    ], rules=[_has_an_axis]))),
])


# --- serial.yaml ------------------------------------------------------------------------

def _backoff_max_not_below_min(section, path, context):
    low, high = section["reopen_backoff_min_s"], section["reopen_backoff_max_s"]
    if high < low:
        context.fail(path + ["reopen_backoff_max_s"], "must be at least reopen_backoff_min_s "
                     "(%r), not %r (s)" % (low, high))


def _calibration(kind):
    return Section([
        ("sign", Choice(1, -1)),
        ("scale", Number(positive=True)),
        ("offset", Number(JOINT_KINDS[kind][0])),
    ])


#: The keys of serial.yaml's serial section and their rules; a ROS parameter that
#: overrides one is checked by the same rule (link/settings.py).
SERIAL_SETTINGS = [
    ("port", Text()),
    ("baud", Number("bit/s", positive=True, whole=True)),
    ("calibration", PerJoint(_calibration)),
    ("reopen_backoff_min_s", Number("s", positive=True)),
    ("reopen_backoff_max_s", Number("s", positive=True)),
    ("socket_connect_timeout_s", Number("s", positive=True)),
    ("socket_silence_s", Number("s", positive=True)),
    ("latest_rate_hz", Number("Hz", positive=True)),
]
SERIAL = Section([("serial", Section(SERIAL_SETTINGS, rules=[_backoff_max_not_below_min]))])


# --- health.yaml and sensors.yaml -------------------------------------------------------

HEALTH = Section([("health", Section([
    # Below one period a link is stale between any two frames.
    ("stale_periods", Number("frame periods", minimum=1)),
    ("stale_min_s", Number("s", minimum=0)),
    # Below 1 the link's own rhythm of deliveries would be called stale.
    ("stale_delivery_factor", Number(minimum=1)),
    ("nominal_rate_hz", Number("Hz", positive=True)),
    ("frozen_after_s", Number("s", positive=True)),
    ("command_move_lsb", Number("sensor steps", minimum=0)),
    ("command_timeout_s", Number("s", positive=True)),
    ("limit_tolerance_rad", Number("rad", minimum=0)),
    ("limit_tolerance_m", Number("m", minimum=0)),
    # Below 1 a joint moving at its velocity limit would be called a jump.
    ("jump_factor", Number(minimum=1)),
    ("flag_hold_s", Number("s", minimum=0)),
]))])

AT_REST = ("dithers", "holds")

SENSORS = Section([("sensors", PerJoint(lambda kind: Section([
    ("lsb", Number(JOINT_KINDS[kind][0], positive=True)),
    ("noise_lsb", Number("sensor steps", minimum=0)),
    ("at_rest", Choice(*AT_REST)),
])))])


# --- liveness.yaml ----------------------------------------------------------------------

def _silence_beyond_two_periods(section, path, context):
    period, silent = section["report_period_s"], section["silent_after_s"]
    if silent < 2 * period:
        context.fail(path + ["silent_after_s"], "must be at least twice report_period_s "
                     "(%r), not %r (s): one late report would be called silence"
                     % (period, silent))


def _lifetime_beyond_a_period(section, path, context):
    period, lifetime = section["report_period_s"], section["marker_lifetime_s"]
    if lifetime <= period:
        context.fail(path + ["marker_lifetime_s"], "must be more than report_period_s "
                     "(%r), not %r (s): markers would vanish between two refreshes"
                     % (period, lifetime))


LIVENESS = Section([("liveness", Section([
    ("report_period_s", Number("s", positive=True)),
    ("silent_after_s", Number("s", positive=True)),
    ("start_grace_s", Number("s", minimum=0)),
    ("check_rate_hz", Number("Hz", positive=True)),
    ("tf_lag_s", Number("s", positive=True)),
    ("marker_lifetime_s", Number("s", positive=True)),
], rules=[_silence_beyond_two_periods, _lifetime_beyond_a_period]))])


# --- clearance.yaml ---------------------------------------------------------------------

def _warnings_beyond_contact(section, path, context):
    for key in ("warn_distance_m", "self_warn_distance_m"):
        if not section[key] > section["contact_distance_m"]:
            context.fail(path + [key], "must be larger than contact_distance_m (%r), not %r"
                         % (section["contact_distance_m"], section[key]))


def _never_margin_covers_the_warnings(section, path, context):
    largest = max(section["warn_distance_m"], section["self_warn_distance_m"])
    if section["never_margin_m"] < largest:
        context.fail(path + ["never_margin_m"], "must be at least the warning distances "
                     "(%r): a pair left out of the checks must never come close enough to "
                     "warn, not %r" % (largest, section["never_margin_m"]))


CLEARANCE = Section([("clearance", Section([
    ("warn_distance_m", Number("m", positive=True)),
    ("self_warn_distance_m", Number("m", positive=True)),
    # 0 is contact itself; below 0 would call overlapping hulls clear.
    ("contact_distance_m", Number("m", minimum=0)),
    ("rate_hz", Number("Hz", positive=True)),
    ("hull_part_gap_m", Number("m", positive=True)),
    ("never_margin_m", Number("m", positive=True)),
    # 0 would drop every range on arrival: the seabed never checked.
    ("altimeter_timeout_s", Number("s", positive=True)),
], rules=[_warnings_beyond_contact, _never_margin_covers_the_warnings]))])


# --- allowed_collisions.yaml ------------------------------------------------------------

def _link_pair():
    return [("a", Text(identifier=True)), ("b", Text(identifier=True))]


def _pairs_named_once(section, path, context):
    """A pair left out twice (or a link paired with itself) is a broken generator."""
    seen = {}
    for index, item in enumerate(section["pairs"]):
        if item["a"] == item["b"]:
            context.fail(path + ["pairs", index, "b"], "must differ from a, not %r"
                         % (item["b"],))
        pair = frozenset((item["a"], item["b"]))
        if pair in seen:
            context.fail(path + ["pairs", index], "names the pair %s, %s of pairs[%d] again"
                         % (item["a"], item["b"], seen[pair]))
        seen[pair] = index


def _never_pairs_beyond_the_margin(section, path, context):
    """A 'never' pair seen within the margin could warn: it must be checked."""
    for index, item in enumerate(section["pairs"]):
        if item["reason"] == "never" and not item["min_distance_m"] > section["never_margin_m"]:
            context.fail(path + ["pairs", index, "min_distance_m"], "is %r, not above "
                         "never_margin_m (%r): the pair must be checked"
                         % (item["min_distance_m"], section["never_margin_m"]))


#: Why a pair of links is left out (raptor_viz.clearance.allowed) and the value each
#: reason records.
ALLOWED_REASONS = collections.OrderedDict([
    ("adjacent", []),
    ("always", [("contact_fraction", Number(minimum=0))]),
    ("never", [("min_distance_m", Number("m"))]),
])

ALLOWED_COLLISIONS = Section([("allowed_collisions", Section([
    ("method", Text()),
    ("samples", Number("samples", minimum=0, whole=True)),
    ("seed", Number(minimum=0, whole=True)),
    ("never_margin_m", Number("m", positive=True)),
    ("always_fraction", Number(positive=True)),
    ("pairs", List(Variant("reason", [(reason, _link_pair() + value)
                                      for reason, value in ALLOWED_REASONS.items()]),
                   what="pairs", empty=True)),
    ("checked", List(Section(_link_pair() + [("min_distance_m", Number("m"))]),
                     what="pairs", empty=True)),
], rules=[_pairs_named_once, _never_pairs_beyond_the_margin]))])


# --- config/vehicle/*.yaml --------------------------------------------------------------

#: The frame a vehicle's shapes are given in: the arm's mount frame.
VEHICLE_FRAME = "base_link"


def _in_the_arms_mount_frame(section, path, context):
    if section["frame"] != VEHICLE_FRAME:
        context.fail(path + ["frame"], "must be %s (the arm's mount frame, in which the "
                     "shapes are given), not %r" % (VEHICLE_FRAME, section["frame"]))


#: No vehicle part is bigger, or farther from base_link on any axis, than this (m). The
#: largest work-class ROVs are about 3.5 m long and 2.5 m high; a shape of 1e6 m or at
#: x = 1e300 is a typing error that put a false contact on screen (issue 20), so it is
#: refused. Generous, so that a tether management system or a skid still fits.
VEHICLE_EXTENT_M = 20.0
#: A shape's angles (rad) are within a full turn either way.
VEHICLE_ANGLE_RAD = 2 * math.pi


def _within(extent, unit):
    return Number(unit, minimum=-extent, maximum=extent)


#: A shape's pose in base_link (URDF origin convention) and where its numbers come from.
_SHAPE_POSE = [
    ("xyz", List(_within(VEHICLE_EXTENT_M, "m"), 3, "numbers")),
    ("rpy", List(_within(VEHICLE_ANGLE_RAD, "rad"), 3, "numbers")),
    ("source", Text()),
]
#: type -> its size keys (metres): a box's full side lengths, a cylinder along its z.
_SIZE = Number("m", positive=True, maximum=VEHICLE_EXTENT_M)
VEHICLE_SHAPES = collections.OrderedDict([
    ("box", [("size", List(_SIZE, 3, "numbers"))]),
    ("cylinder", [("radius", _SIZE), ("length", _SIZE)]),
])

#: The vehicle's altimeter, if it has one (raptor_clearance's seabed): its height above
#: base_link's origin (m, any sign: negative below it, as on a skid), where that number
#: comes from, and optionally frame_id, the header.frame_id its sensor_msgs/Range
#: messages carry: given, a range in any other frame is refused (another sensor's, or
#: one mounted elsewhere, would place the seabed wrongly); left out, the frame is not
#: checked (raptor_clearance's "Seabed" status says so).
VEHICLE_ALTIMETER = Section([
    ("offset_m", _within(VEHICLE_EXTENT_M, "m")),
    ("source", Text()),
    ("frame_id", Optional(Text())),
])

VEHICLE = Section([("vehicle", Section([
    ("name", Text()),
    ("frame", Text()),
    ("shapes", Named(Variant("type", [(kind, sizes + _SHAPE_POSE)
                                      for kind, sizes in VEHICLE_SHAPES.items()]))),
    ("altimeter", Optional(VEHICLE_ALTIMETER)),
], rules=[_in_the_arms_mount_frame]))])


#: Every file of config/raptor, by name. test_data_validation.py checks that each file
#: there has its schema here and passes it.
#: config/raptor/camera_alignment.yaml: when raptor_align_camera refuses its views
#: (src/raptor_viz/camera/alignment.py, docs/camera.md).
CAMERA_ALIGNMENT = Section([("camera_alignment", Section([
    ("min_views", Number(whole=True, minimum=4)),
    ("min_spread_ratio", Number(positive=True)),
    ("min_image_spread_ratio", Number(positive=True)),
    ("min_distinct_mm", Number(unit="mm", positive=True)),
    ("max_uncertainty_mm", Number(unit="mm", positive=True)),
    ("max_uncertainty_deg", Number(unit="deg", positive=True)),
]))])


SCHEMAS = collections.OrderedDict([
    ("joints.yaml", JOINTS),
    ("joint_limits.yaml", JOINT_LIMITS),
    ("kinematics.yaml", KINEMATICS),
    ("collision.yaml", COLLISION),
    ("serial.yaml", SERIAL),
    ("health.yaml", HEALTH),
    ("liveness.yaml", LIVENESS),
    ("sensors.yaml", SENSORS),
    ("clearance.yaml", CLEARANCE),
    ("allowed_collisions.yaml", ALLOWED_COLLISIONS),
    ("camera_alignment.yaml", CAMERA_ALIGNMENT),
])
#: The folders of config/ whose every file follows one schema, whatever its name:
#: config/vehicle/ holds one vehicle per file, and a user's own vehicle file (given by
#: path) is one too.
FOLDER_SCHEMAS = collections.OrderedDict([("vehicle", VEHICLE)])
#: The files whose sections are keyed by joint names: they need joints.yaml's joints.
NEEDS_JOINTS = ("joint_limits.yaml", "kinematics.yaml", "serial.yaml", "sensors.yaml")


def joint_kinds(joints_document):
    """name -> kind (revolute, prismatic), in order, of a valid joints.yaml document."""
    return collections.OrderedDict((e["name"], e["type"]) for e in joints_document["joints"])


def schema_of(name, model="raptor"):
    """The schema of config/<model>/<name>: SCHEMAS' for config/raptor, the folder's own
    (FOLDER_SCHEMAS) for every file of config/vehicle."""
    if model in FOLDER_SCHEMAS:
        return FOLDER_SCHEMAS[model]
    if model == "raptor" and name in SCHEMAS:
        return SCHEMAS[name]
    raise ValueError("no schema for a data file named %r in config/%s (known: %s, and "
                     "every file of %s)" % (name, model, ", ".join(SCHEMAS),
                                            ", ".join("config/%s" % f for f in FOLDER_SCHEMAS)))


def validate(name, document, where, joints=None, model="raptor"):
    """Checks a parsed data file against the schema of config/<model>/<name> ("health.yaml"
    ...; model "vehicle": any vehicle file); where: the file as shown in the error;
    joints: name -> kind (joint_kinds()) for the files of NEEDS_JOINTS. Returns the
    document; raises DataFileError."""
    schema = schema_of(name, model)
    needs_joints = model == "raptor" and name in NEEDS_JOINTS
    if needs_joints and joints is None:
        raise ValueError("validating %s needs the joints of joints.yaml" % name)
    schema.check(document, [], Context(where, joints))
    return document

"""The joint registry: every joint's name, order, kind, units, display name and limits.

One source for all of them: config/raptor/joints.yaml (names, order, kind, display) and
config/raptor/joint_limits.yaml (limits, with their sources). Every other module asks
the registry; none keeps a list of joint names or tests a name for its unit.

A JointRegistry is an ordered mapping name -> Joint, so code that needs only limits
reads registry[name].lower, .upper, .velocity, .effort. Values are SI: radians (rad/s)
for revolute joints, metres (m/s) for prismatic ones.
"""
import collections
import collections.abc
import math

from raptor_viz.model import data_files

#: Per URDF joint type: its SI unit and the display units it may be shown in, each with
#: the factor from SI to that unit.
KINDS = {
    "revolute": ("rad", {"deg": 180.0 / math.pi, "rad": 1.0}),
    "prismatic": ("m", {"mm": 1000.0, "m": 1.0}),
}
#: How a display unit is written after a number; in plain ASCII for rviz's text markers,
#: whose font has no degree sign.
UNIT_SUFFIX = {"deg": "\u00b0", "rad": " rad", "mm": " mm", "m": " m"}
ASCII_UNIT_SUFFIX = {"deg": " deg", "rad": " rad", "mm": " mm", "m": " m"}

JointLimit = collections.namedtuple("JointLimit", "lower upper velocity effort")


class Joint(collections.namedtuple(
        "Joint", "name index kind unit display_unit display_name lower upper velocity "
                 "effort")):
    """One joint. index: its place in the registry (and in a serial frame)."""
    __slots__ = ()

    @property
    def limit(self):
        return JointLimit(self.lower, self.upper, self.velocity, self.effort)

    @property
    def display_factor(self):
        return KINDS[self.kind][1][self.display_unit]

    def to_display(self, value):
        """SI -> the display unit (deg or mm). Works on numpy arrays too."""
        return value * self.display_factor

    def format(self, value, signed=False, digits=1, ascii_only=False):
        """A value in SI as people read it: '12.5°', '42.0 mm', 'NaN', '\u2014' for None."""
        if value is None:
            return "\u2014"
        if not math.isfinite(value):
            return "NaN"
        shown = round(self.to_display(value), digits) + 0.0   # no "-0.0"
        text = ("%+.*f" if signed and shown else "%.*f") % (digits, shown)
        return text + (ASCII_UNIT_SUFFIX if ascii_only else UNIT_SUFFIX)[self.display_unit]


class JointRegistry(collections.abc.Mapping):
    """The joints in order; a mapping name -> Joint."""

    def __init__(self, joints):
        self._joints = collections.OrderedDict((j.name, j) for j in joints)
        self.names = tuple(self._joints)

    def __getitem__(self, name):
        return self._joints[name]

    def __iter__(self):
        return iter(self._joints)

    def __len__(self):
        return len(self._joints)

    def index(self, name):
        return self._joints[name].index

    def of_kind(self, kind):
        """Names of the joints of one URDF type, in order."""
        return tuple(j.name for j in self._joints.values() if j.kind == kind)

    def limits(self):
        """name -> JointLimit (SI), in order."""
        return collections.OrderedDict((n, j.limit) for n, j in self._joints.items())


class RegistryError(ValueError):
    """A data file that does not describe the joints consistently; says file and key."""


def _limit(name, entry, where):
    try:
        if "lower_deg" in entry:
            lower, upper = math.radians(entry["lower_deg"]), math.radians(entry["upper_deg"])
        else:
            lower, upper = float(entry["lower"]), float(entry["upper"])
        return JointLimit(lower, upper, float(entry["velocity"]), float(entry["effort"]))
    except KeyError as error:
        raise RegistryError("%s: joint_limits.%s has no %s" % (where, name, error))


def from_documents(joints_document, limits_document, joints_file="joints.yaml",
                   limits_file="joint_limits.yaml"):
    """The registry from the parsed joints.yaml and joint_limits.yaml."""
    limits = limits_document["joint_limits"]
    entries = joints_document["joints"]
    names = [entry["name"] for entry in entries]
    if len(set(names)) != len(names):
        raise RegistryError("%s: a joint is named twice in %s" % (joints_file, names))
    missing = [n for n in names if n not in limits]
    extra = [n for n in limits if n not in names]
    if missing or extra:
        raise RegistryError("%s: joint_limits must name the joints of %s: missing %s, "
                            "unknown %s" % (limits_file, joints_file, missing, extra))
    joints = []
    for index, entry in enumerate(entries):
        name, kind, display_unit = entry["name"], entry["type"], entry["display_unit"]
        if kind not in KINDS:
            raise RegistryError("%s: joints[%d].type is %r, not one of %s"
                                % (joints_file, index, kind, sorted(KINDS)))
        if display_unit not in KINDS[kind][1]:
            raise RegistryError("%s: joints[%d].display_unit %r does not fit a %s joint "
                                "(%s)" % (joints_file, index, display_unit, kind,
                                          ", ".join(sorted(KINDS[kind][1]))))
        limit = _limit(name, limits[name], limits_file)
        joints.append(Joint(name, index, kind, KINDS[kind][0], display_unit,
                            str(entry.get("display_name", name)), *limit))
    return JointRegistry(joints)


def from_yaml(limits_document, joints_document=None):
    """The registry with other limits (a parsed joint_limits.yaml): for tests and tools."""
    if joints_document is None:
        joints_document = data_files.load_yaml("joints.yaml")
    return from_documents(joints_document, limits_document)


_LOADED = None


def load():
    """The package's own registry (config/raptor/joints.yaml and joint_limits.yaml)."""
    global _LOADED
    if _LOADED is None:
        _LOADED = from_documents(data_files.load_yaml("joints.yaml"),
                                 data_files.load_yaml("joint_limits.yaml"))
    return _LOADED


def ranges(limits):
    """name -> (lower, upper), the form the motions take."""
    return {name: (limit.lower, limit.upper) for name, limit in limits.items()}

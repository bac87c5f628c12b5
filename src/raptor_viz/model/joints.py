"""Joint limits from config/raptor/joint_limits.yaml, in SI units (rad, rad/s; m, m/s)."""
import collections
import math

from raptor_viz.model import data_files

JointLimit = collections.namedtuple("JointLimit", "lower upper velocity effort")


def from_yaml(document):
    limits = collections.OrderedDict()
    for name, entry in document["joint_limits"].items():
        if "lower_deg" in entry:
            lower, upper = math.radians(entry["lower_deg"]), math.radians(entry["upper_deg"])
        else:
            lower, upper = float(entry["lower"]), float(entry["upper"])
        limits[name] = JointLimit(lower, upper, float(entry["velocity"]), float(entry["effort"]))
    return limits


def load():
    return from_yaml(data_files.load_yaml("joint_limits.yaml"))


def ranges(limits):
    """name -> (lower, upper), the form the motions take."""
    return {name: (limit.lower, limit.upper) for name, limit in limits.items()}

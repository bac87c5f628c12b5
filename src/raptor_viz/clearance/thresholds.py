"""The clearance thresholds (config/raptor/clearance.yaml) and the severity of a distance.

Levels are the project's one severity table (raptor_viz.link.severity, diagnostic_msgs
numbers): ERROR at contact, WARN closer than the warning distance, OK otherwise. The arm's
own links (self) have their own, smaller warning distance: the folded arm holds them a
few centimetres apart (docs/clearance.md), the vehicle and the seabed are kept farther.
"""
import collections

from raptor_viz.link import severity
from raptor_viz.model import data_files

#: clearance.yaml's keys, in the file's order (their rules: model/validation.py CLEARANCE).
KEYS = ("warn_distance_m", "self_warn_distance_m", "contact_distance_m", "rate_hz",
        "hull_part_gap_m", "never_margin_m", "altimeter_timeout_s")

Thresholds = collections.namedtuple("Thresholds", KEYS)


def default_path():
    return data_files.config_path("clearance.yaml")


def load(path=None):
    """Thresholds from clearance.yaml (default: the package's), validated
    (model/validation.py): DataFileError naming file and key otherwise."""
    section = data_files.load_yaml("clearance.yaml", path=path)["clearance"]
    return Thresholds(**{key: float(section[key]) for key in KEYS})


def level(distance, thresholds, self_pair=False):
    """severity.ERROR at contact (distance <= contact distance, overlaps included) and
    for a distance that is not a number; severity.WARN below the warning distance (the
    self one for two links of the arm); else severity.OK."""
    if distance != distance or distance <= thresholds.contact_distance_m:
        return severity.ERROR
    warn = thresholds.self_warn_distance_m if self_pair else thresholds.warn_distance_m
    if distance < warn:
        return severity.WARN
    return severity.OK

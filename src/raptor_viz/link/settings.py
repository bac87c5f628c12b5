"""The serial link's settings (config/raptor/serial.yaml) and the joint calibration."""
import collections

from raptor_viz.model import data_files

Calibration = collections.namedtuple("Calibration", "sign scale offset")


def load(overrides=None):
    """serial.yaml's `serial` section with `overrides` (e.g. ROS params) applied on top."""
    settings = dict(data_files.load_yaml("serial.yaml")["serial"])
    for key, value in (overrides or {}).items():
        if key not in settings:
            raise KeyError("unknown serial setting %r (serial.yaml has %s)"
                           % (key, ", ".join(sorted(settings))))
        settings[key] = value
    return settings


def calibrations(settings, names):
    """Per joint of `names` (the registry's, in frame order): q = sign * scale * raw +
    offset."""
    result = []
    for name in names:
        if name not in settings["calibration"]:
            raise ValueError("serial.yaml: serial.calibration has no entry for %s" % name)
        entry = settings["calibration"][name]
        sign = int(entry["sign"])
        if sign not in (1, -1):
            raise ValueError("calibration of %s: sign must be +1 or -1, not %r" % (name, sign))
        result.append(Calibration(sign, float(entry["scale"]), float(entry["offset"])))
    return result


def apply(calibration, raw_values):
    """Measured joint values. NaN stays NaN; nothing is clamped."""
    return [c.sign * c.scale * raw + c.offset for c, raw in zip(calibration, raw_values)]

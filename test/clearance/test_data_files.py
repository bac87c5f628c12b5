"""clearance.yaml and the vehicle files: the package's load; a bad value stops the load
with one line naming the file and the key (nothing defaulted, clamped or dropped)."""
import copy

import numpy as np
import pytest
import yaml

from raptor_viz.clearance import thresholds, vehicle
from raptor_viz.link import severity
from raptor_viz.model.data_errors import DataFileError


def write(tmp_path, name, document):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(document))
    return str(path)


def package_document(path):
    with open(path, encoding="utf-8") as stream:
        return yaml.safe_load(stream)


# ----------------------------------------------------------------------- clearance.yaml
def test_the_package_thresholds_load():
    limits = thresholds.load()
    assert 0.0 <= limits.contact_distance_m < limits.self_warn_distance_m
    assert limits.self_warn_distance_m <= limits.warn_distance_m <= limits.never_margin_m
    assert limits.rate_hz >= 100.0   # issue 10: at least 100 poses/s


@pytest.mark.parametrize("key, value, message", [
    ("warn_distance_m", None, r"clearance.warn_distance_m is missing"),
    ("warn_distance_m", float("nan"), r"clearance.warn_distance_m must be finite"),
    ("warn_distance_m", -0.1, r"clearance.warn_distance_m must be positive, not -0.1 \(m\)"),
    ("rate_hz", "fast", r"clearance.rate_hz must be a number"),
    ("contact_distance_m", -0.01,
     r"clearance.contact_distance_m must be at least 0, not -0.01 \(m\)"),
    ("self_warn_distance_m", 0.0, r"clearance.self_warn_distance_m must be positive, not 0.0"),
    ("contact_distance_m", 0.1,
     r"clearance.warn_distance_m must be larger than contact_distance_m \(0.1\), not 0.1"),
    ("never_margin_m", 0.05, r"clearance.never_margin_m must be at least the warning"),
    ("warn_distnce_m", 0.1, r"clearance.warn_distnce_m is not a known key \(known: "),
    ("rate_hz", True, r"clearance.rate_hz must be a number, not True"),
    ("altimeter_timeout_s", None, r"clearance.altimeter_timeout_s is missing"),
    ("altimeter_timeout_s", 0.0,
     r"clearance.altimeter_timeout_s must be positive, not 0.0 \(s\)"),
    ("altimeter_timeout_s", -2.0,
     r"clearance.altimeter_timeout_s must be positive, not -2.0 \(s\)"),
    ("altimeter_timeout_s", float("inf"), r"clearance.altimeter_timeout_s must be finite"),
    ("altimeter_timeout_s", "2 s", r"clearance.altimeter_timeout_s must be a number, not '2 s'"),
])
def test_a_bad_threshold_is_one_line_naming_file_and_key(tmp_path, key, value, message):
    document = package_document(thresholds.default_path())
    if value is None:
        del document["clearance"][key]
    else:
        document["clearance"][key] = value
    path = write(tmp_path, "clearance.yaml", document)
    with pytest.raises(DataFileError, match=message) as error:
        thresholds.load(path)
    assert str(error.value).startswith(path + ": ")
    assert "\n" not in str(error.value)


def test_levels_follow_the_thresholds():
    limits = thresholds.load()
    level = thresholds.level
    assert level(-0.01, limits) == severity.ERROR           # overlap
    assert level(limits.contact_distance_m, limits) == severity.ERROR
    assert level(float("nan"), limits) == severity.ERROR    # unknown is not clear
    assert level(limits.warn_distance_m - 1e-6, limits) == severity.WARN
    assert level(limits.warn_distance_m, limits) == severity.OK
    assert level(limits.self_warn_distance_m - 1e-6, limits, self_pair=True) == severity.WARN
    assert level(limits.self_warn_distance_m, limits, self_pair=True) == severity.OK
    assert level(limits.self_warn_distance_m, limits) == severity.WARN   # vehicle: farther
    assert level(float("inf"), limits) == severity.OK


# ---------------------------------------------------------------------------- vehicle
def test_the_default_vehicle_loads_in_base_link():
    loaded = vehicle.load()
    assert loaded.frame == "base_link"
    names = [shape.name for shape in loaded.shapes]
    assert {"frame", "skid", "pilot_camera"} <= set(names)
    for shape in loaded.shapes:
        assert all(d > 0 for d in shape.dimensions)
        assert np.allclose(shape.pose[:3, :3] @ shape.pose[:3, :3].T, np.eye(3))


def test_every_vehicle_shape_says_where_its_numbers_come_from():
    document = package_document(vehicle.default_path())
    for name, entry in document["vehicle"]["shapes"].items():
        assert entry.get("source"), name


def broken(change):
    document = copy.deepcopy(package_document(vehicle.default_path()))
    change(document["vehicle"])
    return document


@pytest.mark.parametrize("change, message", [
    (lambda v: v["shapes"]["frame"].pop("size"), r"vehicle.shapes.frame.size is missing"),
    (lambda v: v["shapes"]["skid"].update(type="sphere"),
     r"vehicle.shapes.skid.type must be one of box, cylinder, not 'sphere'"),
    (lambda v: v["shapes"]["frame"]["size"].__setitem__(1, -1.7),
     r"vehicle.shapes.frame.size\[1\] must be positive, not -1.7 \(m\)"),
    (lambda v: v["shapes"]["pilot_camera"].update(radius=float("nan")),
     r"vehicle.shapes.pilot_camera.radius must be finite"),
    (lambda v: v["shapes"]["porch"]["xyz"].__setitem__(2, float("inf")),
     r"vehicle.shapes.porch.xyz\[2\] must be finite"),
    (lambda v: v["shapes"]["porch"].update(rpy=[0, 0]),
     r"vehicle.shapes.porch.rpy must be a list of 3 numbers"),
    (lambda v: v["shapes"]["light_port"].update(lenght=0.1),
     r"vehicle.shapes.light_port.lenght is not a known key \(known: type, radius, length, "),
    (lambda v: v["shapes"]["porch"].pop("source"), r"vehicle.shapes.porch.source is missing"),
    (lambda v: v["shapes"].clear(), r"vehicle.shapes must not be empty"),
    (lambda v: v.update(frame="rov_frame"), r"vehicle.frame must be base_link"),
    (lambda v: v.pop("shapes"), r"vehicle.shapes is missing"),
    (lambda v: v["altimeter"].pop("offset_m"), r"vehicle.altimeter.offset_m is missing"),
    (lambda v: v["altimeter"].pop("source"), r"vehicle.altimeter.source is missing"),
    (lambda v: v["altimeter"].update(offset_m=float("nan")),
     r"vehicle.altimeter.offset_m must be finite, not nan"),
    (lambda v: v["altimeter"].update(offset_m="-1 m"),
     r"vehicle.altimeter.offset_m must be a number, not '-1 m'"),
    (lambda v: v["altimeter"].update(offset_m=None),
     r"vehicle.altimeter.offset_m must be a number, not None"),
    (lambda v: v["altimeter"].update(ofset_m=-1.0),
     r"vehicle.altimeter.ofset_m is not a known key \(known: offset_m, source, frame_id\)"),
    (lambda v: v.update(altimeter=-1.0), r"vehicle.altimeter must be a mapping of keys"),
    (lambda v: v.update(altimeter=None), r"vehicle.altimeter must be a mapping of keys"),
    # physical bounds (issue 20: a 1e6 m box or a shape at 1e300 gave a false contact)
    (lambda v: v["shapes"]["frame"]["size"].__setitem__(0, 1e6),
     r"vehicle.shapes.frame.size\[0\] must be at most 20, not 1000000.0 \(m\)"),
    (lambda v: v["shapes"]["porch"]["xyz"].__setitem__(0, 1e300),
     r"vehicle.shapes.porch.xyz\[0\] must be at most 20, not 1e\+300 \(m\)"),
    (lambda v: v["shapes"]["porch"]["xyz"].__setitem__(1, -25.0),
     r"vehicle.shapes.porch.xyz\[1\] must be at least -20, not -25.0 \(m\)"),
    (lambda v: v["shapes"]["pilot_camera"].update(length=0.0),
     r"vehicle.shapes.pilot_camera.length must be positive, not 0.0"),
    (lambda v: v["shapes"]["porch"]["rpy"].__setitem__(2, 1e300),
     r"vehicle.shapes.porch.rpy\[2\] must be at most 6.28319, not 1e\+300 \(rad\)"),
    (lambda v: v["altimeter"].update(offset_m=-1e9),
     r"vehicle.altimeter.offset_m must be at least -20, not -1000000000.0 \(m\)"),
])
def test_a_bad_vehicle_is_one_line_naming_file_and_key(tmp_path, change, message):
    path = write(tmp_path, "vehicle.yaml", broken(change))
    with pytest.raises(DataFileError, match=message) as error:
        vehicle.load(path)
    assert str(error.value).startswith(path + ": ")
    assert "\n" not in str(error.value)


def test_the_altimeter_is_vehicle_data_and_optional(tmp_path):
    # the default vehicle's example altimeter, said to be an example, with its source
    document = package_document(vehicle.default_path())
    assert vehicle.load().altimeter_offset_m == document["vehicle"]["altimeter"]["offset_m"]
    assert document["vehicle"]["altimeter"]["source"].startswith("example")
    # a vehicle file without one has none: nothing assumed in its place
    without = broken(lambda v: v.pop("altimeter"))
    assert vehicle.load(write(tmp_path, "vehicle.yaml", without)).altimeter_offset_m is None


def test_a_missing_vehicle_file_is_one_line(tmp_path):
    with pytest.raises(DataFileError, match=r"nowhere.yaml: cannot be read"):
        vehicle.load(str(tmp_path / "nowhere.yaml"))

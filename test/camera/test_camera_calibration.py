"""The camera calibration file: what ROS's cameracalibrator.py writes is read with the
same numbers as ROS's own parser reads, and a bad file is one line naming the key."""
import os

import pytest
import yaml

from raptor_viz.camera import calibration
from raptor_viz.model.data_errors import DataFileError

from conftest import PACKAGE_DIR

EXAMPLE = os.path.join(PACKAGE_DIR, "config", "camera", "synthetic_camera_calibration.yaml")


HERE = os.path.dirname(os.path.abspath(__file__))


def calibrator_yaml(model="plumb_bob"):
    """A file as cameracalibrator.py's "commit" writes it (camera_calibration's own
    formatter, Calibrator.lryaml, wrote these fixtures: it cannot be imported here, as
    its module needs cv_bridge, which the tests do not), of a real-looking lens: barrel
    distortion, an off-centre principal point, a rectification that is no identity."""
    with open(os.path.join(HERE, "cameracalibrator_%s.yaml" % model), encoding="utf-8") as f:
        return f.read()


@pytest.mark.parametrize("model", ["plumb_bob", "equidistant"])
def test_a_file_of_cameracalibrator_reads_as_ros_reads_it(model):
    import camera_calibration_parsers
    path = os.path.join(HERE, "cameracalibrator_%s.yaml" % model)
    ours = calibration.read(path)
    name, info = camera_calibration_parsers.readCalibration(path)
    assert (ours.camera_name, ours.width, ours.height, ours.distortion_model) == \
        (name, info.width, info.height, info.distortion_model)
    for key in "DKRP":
        assert list(getattr(ours, key)) == list(getattr(info, key)), key
    assert ours.D[0] == pytest.approx(-0.28734 if model == "plumb_bob" else 0.01)


def test_the_shipped_example_reads_as_ros_reads_it():
    import camera_calibration_parsers
    ours = calibration.read(EXAMPLE)
    name, info = camera_calibration_parsers.readCalibration(EXAMPLE)
    assert name == ours.camera_name == "synthetic_camera"
    assert list(info.K) == ours.K and list(info.P) == ours.P and list(info.D) == ours.D
    # Its stated origin: rviz's Operator view, 0.9 rad vertical angle of view, 320 x 240.
    assert calibration.field_of_view(ours)[1] == pytest.approx(0.9, abs=1e-6)
    assert (ours.width, ours.height) == (320, 240)


def with_change(change):
    document = yaml.safe_load(calibrator_yaml())
    change(document)
    return document


def set_key(*keys_and_value):
    *keys, value = keys_and_value

    def change(document):
        target = document
        for key in keys[:-1]:
            target = target[key]
        target[keys[-1]] = value
    return change


def delete_key(key):
    return lambda document: document.pop(key)


BAD = [
    (set_key("image_width", 640.5), "image_width must be a whole number, not 640.5"),
    (set_key("image_height", 0), "image_height must be positive, not 0 (pixels)"),
    (delete_key("camera_name"), "camera_name is missing"),
    (set_key("lens", "wide"), "lens is not a known key (known: image_width, "),
    (set_key("camera_matrix", "rows", 4), "camera_matrix.rows must be one of 3, not 4"),
    (set_key("camera_matrix", "data", [1.0] * 8), "camera_matrix.data must be a list of 9 numbers"),
    (set_key("camera_matrix", "data", [0, 0, 320, 0, 600, 240, 0, 0, 1]),
     "camera_matrix.data must have positive focal lengths fx, fy (pixels), not 0, 600"),
    (set_key("camera_matrix", "data", [600, 0, 320, 0, 600, 240, 0, 1, 1]),
     "camera_matrix.data must have a last row of 0, 0, 1"),
    (set_key("distortion_model", "fisheye"),
     "distortion_model must be one of equidistant, plumb_bob, rational_polynomial, not 'fisheye'"),
    (set_key("distortion_coefficients", "cols", 8),
     "distortion_coefficients.cols must be 5 for distortion_model plumb_bob, not 8"),
    (set_key("distortion_coefficients", "data", [0.1, 0.2]),
     "distortion_coefficients.data must be a list of 5 numbers for distortion_model plumb_bob"),
    (set_key("rectification_matrix", "data", [2, 0, 0, 0, 1, 0, 0, 0, 1]),
     "rectification_matrix.data must be a rotation"),
    (set_key("projection_matrix", "cols", 3), "projection_matrix.cols must be one of 4, not 3"),
    (set_key("projection_matrix", "data", [float("nan")] + [0.0] * 11),
     "projection_matrix.data[0] must be finite, not nan"),
]


@pytest.mark.parametrize("change, message", BAD)
def test_a_bad_file_is_one_line_naming_the_key(tmp_path, change, message):
    path = tmp_path / "ost.yaml"
    path.write_text(yaml.safe_dump(with_change(change)))
    with pytest.raises(DataFileError) as error:
        calibration.read(str(path))
    text = str(error.value)
    assert text.startswith(str(path) + ": ") and message in text, text
    assert "\n" not in text


def test_a_missing_or_unreadable_file_is_named(tmp_path):
    with pytest.raises(DataFileError, match="nothere.yaml: no such file"):
        calibration.read(str(tmp_path / "nothere.yaml"))
    (tmp_path / "broken.yaml").write_text("image_width: [640\n")
    with pytest.raises(DataFileError, match="broken.yaml: is not valid YAML"):
        calibration.read(str(tmp_path / "broken.yaml"))
    (tmp_path / "list.yaml").write_text("- 1\n")
    with pytest.raises(DataFileError, match="list.yaml: must be a mapping of keys"):
        calibration.read(str(tmp_path / "list.yaml"))


def test_the_url_is_a_file_url_or_a_path():
    assert calibration.path_of("") == ""
    assert calibration.path_of("file:///data/ost%20a.yaml") == "/data/ost a.yaml"
    assert calibration.path_of("/data/ost.yaml") == "/data/ost.yaml"
    for url, problem in (("package://raptor_viz/ost.yaml", "no file:// URL or path"),
                         ("file://rov/ost.yaml", "a file:// URL on another host")):
        with pytest.raises(DataFileError, match=problem):
            calibration.path_of(url)


def test_a_calibration_fits_frames_of_its_own_size_only():
    example = calibration.read(EXAMPLE)
    assert calibration.size_problem(example, 320, 240) == ""
    assert calibration.size_problem(example, 640, 480) == \
        "calibration is for 320x240 pixels, the frames are 640x480"

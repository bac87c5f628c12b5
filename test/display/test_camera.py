"""Camera frames become sensor_msgs/Image fields without cv_bridge."""
import numpy as np
import pytest

from raptor_viz.display import camera


def test_colour_frames_are_bgr8_rows_of_three_bytes():
    frame = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    fields = camera.image_fields(frame)
    assert (fields.height, fields.width, fields.encoding, fields.step) == (2, 3, "bgr8", 9)
    assert fields.data == frame.tobytes()


def test_grey_frames_are_mono8():
    assert camera.image_fields(np.zeros((4, 5), np.uint8)).encoding == "mono8"


def test_other_shapes_are_refused():
    with pytest.raises(ValueError):
        camera.image_fields(np.zeros((4, 5, 4), np.uint8))


def test_devices_are_told_from_files():
    assert camera.is_device("/dev/video0") and camera.is_device("1")
    assert not camera.is_device("/tmp/dive.avi")

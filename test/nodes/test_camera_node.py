"""raptor_camera's CameraNode with a fake capture and clock: camera_info under each
image's header, a calibration of another size refused, a network stream reopened with
backoff and reported stale, and the "Camera" diagnostic's levels."""
import numpy as np
import pytest
import rospy
from diagnostic_msgs.msg import DiagnosticStatus

from raptor_viz.camera import calibration
from raptor_viz.nodes import camera

from conftest import PACKAGE_DIR

EXAMPLE = PACKAGE_DIR + "/config/camera/synthetic_camera_calibration.yaml"


class Recorder(list):
    def publish(self, message):
        self.append(message)


class Clock(object):
    def __init__(self, now=10.0):
        self.t = now

    def __call__(self):
        return rospy.Time.from_sec(self.t)


class FakeCapture(object):
    """Frames, then False (a stream that stops) until more are given."""

    def __init__(self, frames):
        self.frames = list(frames)
        self.released = False

    def read(self):
        return (True, self.frames.pop(0)) if self.frames else (False, None)

    def set(self, prop, value):
        pass

    def release(self):
        self.released = True


def frames(count, width=320, height=240):
    return [np.full((height, width, 3), k, np.uint8) for k in range(count)]


def make(source="/tmp/video.avi", calibrated=True, opener=None, clock=None):
    images, infos, logs = Recorder(), Recorder(), []
    node = camera.CameraNode(source, "camera_optical_frame", images, clock or Clock(),
                             lambda level, text: logs.append((level, text)),
                             opener or (lambda s: FakeCapture(frames(3))),
                             info_publisher=infos,
                             calibration=calibration.read(EXAMPLE) if calibrated else None,
                             calibration_name="synthetic_camera_calibration.yaml")
    return node, images, infos, logs


def test_each_image_has_its_camera_info_under_the_same_header():
    clock = Clock()
    node, images, infos, _ = make(clock=clock)
    for k in range(3):
        clock.t = 10.0 + k / 15.0
        assert node.step()
    assert len(images) == len(infos) == 3
    for image, info in zip(images, infos):
        assert info.header.stamp == image.header.stamp
        assert info.header.frame_id == image.header.frame_id == "camera_optical_frame"
        assert (info.width, info.height) == (image.width, image.height)
    assert list(infos[0].K) == calibration.read(EXAMPLE).K
    assert [i.header.stamp.to_sec() for i in images] == pytest.approx([10.0, 10.0 + 1 / 15.0,
                                                                       10.0 + 2 / 15.0])
    assert node.status()[0] == DiagnosticStatus.OK


def test_a_calibration_of_another_size_is_not_published_and_said_once():
    node, images, infos, logs = make(opener=lambda s: FakeCapture(frames(3, 640, 480)))
    for _ in range(3):
        assert node.step()
    assert len(images) == 3 and infos == []
    errors = [text for level, text in logs if level == "error"]
    assert len(errors) == 1
    assert "calibration is for 320x240 pixels, the frames are 640x480" in errors[0]
    level, message, _ = node.status()
    assert level == DiagnosticStatus.ERROR and "overlay off" in message


def test_without_a_calibration_images_flow_and_the_overlay_is_said_off():
    node, images, infos, logs = make(calibrated=False)
    assert node.step() and len(images) == 1 and infos == []
    assert [level for level, _ in logs].count("warn") == 1
    assert node.status()[:2] == (DiagnosticStatus.WARN, "no calibration: overlay off")


def test_a_stream_that_stops_is_stale_reopened_with_backoff_and_picked_up_again():
    clock = Clock(100.0)
    captures = [FakeCapture(frames(2)), None, None, FakeCapture(frames(1))]
    opened = []

    def opener(source):
        opened.append(source)
        return captures.pop(0)
    node, images, _, logs = make("http://127.0.0.1:8080/video.mjpg", opener=opener, clock=clock)
    assert node.step() and node.step()                      # two frames at 100.0
    clock.t = 101.0
    assert not node.step() and node.capture is None and node.retry_in == 0.5   # dropped
    clock.t = 101.5
    node.check_stale()
    level, message, _ = node.status()
    assert level == DiagnosticStatus.ERROR and message == "stale: last frame 1.5 s ago"
    assert not node.step() and node.retry_in == 1.0          # refused: wait longer
    assert not node.step() and node.retry_in == 2.0
    node.check_stale()
    clock.t = 105.0
    assert node.step()                                       # back
    assert len(images) == 3 and images[-1].header.stamp.to_sec() == 105.0
    assert node.status()[0] == DiagnosticStatus.OK
    stale = [t for level, t in logs if level == "error" and "stale" in t]
    assert len(stale) == 1 and "no frame for 1.5 s" in stale[0]
    assert any("delivers frames again, after 5.0 s" in t for _, t in logs)
    assert node.backoff.delay() == 0.5                       # reset by the frame
    assert len(opened) == 4


def test_a_stale_stream_publishes_nothing_new():
    """Nothing is re-stamped: while no frame comes, no image is published."""
    clock = Clock(100.0)
    captures = [FakeCapture(frames(1))]
    node, images, infos, _ = make("rtsp://cam/main", clock=clock,
                                  opener=lambda s: captures.pop() if captures else None)
    assert node.step()
    for k in range(5):
        clock.t = 100.5 + k
        node.step()
    assert len(images) == len(infos) == 1

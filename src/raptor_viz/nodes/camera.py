"""raptor_camera: a camera device, a network stream or a video file as sensor_msgs/Image
on camera/image_raw, with its calibration on camera/camera_info (docs/camera.md).

Params:
  ~device: /dev/video0, a number, a URL OpenCV's FFmpeg backend opens (rtsp://, http://),
      or a video file, which is looped.
  ~rate: frames per second (Hz, 15) read from a device or a file; a network stream is
      read at its own rate (reading it slower would queue frames in FFmpeg and age them).
  ~frame_id: camera_optical_frame (urdf/camera.xacro: REP-103 optical, z forward).
  ~camera_info_url: the calibration, file:///path or a path, in camera_calibration_parsers'
      YAML; empty: none, the image is shown as before and the overlay is off.
A bad calibration file or config/camera/stream.yaml stops the node with one line naming
the file and the key (exit 2). A missing device is said once and retried; a source that
stops delivering is reported stale on /diagnostics ("Camera", with the last frame's age)
and reopened with backoff (config/camera/stream.yaml). Each frame is published once,
stamped when it was read, with its camera_info under the same header: a stale picture is
never re-stamped to look live.
"""
import sys
import time

import cv2
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
from sensor_msgs.msg import CameraInfo, Image

from raptor_viz.camera import calibration as calibration_file
from raptor_viz.camera import stream
from raptor_viz.display import camera
from raptor_viz.model.data_errors import DataFileError
from raptor_viz.nodes import parameters, reporting, running
from raptor_viz.nodes.master_watch import watch_master

#: Wait before another attempt at a device that is not there (a file or device; network
#: streams back off by config/camera/stream.yaml).
RETRY_S = 1.0


def open_capture(source, settings=None):
    """A cv2.VideoCapture of source, or None when it cannot be opened. A network stream
    gets settings' open and read timeouts: FFmpeg's own are 30 s, during which a lost
    stream would look merely slow."""
    if source.isdigit():
        capture = cv2.VideoCapture(int(source))
    elif settings is not None and stream.is_network(source):
        capture = cv2.VideoCapture(source, cv2.CAP_FFMPEG, [
            cv2.CAP_PROP_OPEN_TIMEOUT_MSEC, int(settings.open_timeout_s * 1000),
            cv2.CAP_PROP_READ_TIMEOUT_MSEC, int(settings.read_timeout_s * 1000)])
    else:
        capture = cv2.VideoCapture(source)
    return capture if capture.isOpened() else None


def camera_info_message(cal):
    """The CameraInfo of a calibration_file.Calibration; its header is set per frame."""
    return CameraInfo(height=cal.height, width=cal.width, distortion_model=cal.distortion_model,
                      D=list(cal.D), K=list(cal.K), R=list(cal.R), P=list(cal.P))


#: stream.py's numbers for callers that give none (the unit tests' fakes).
DEFAULT_SETTINGS = stream.Settings(stale_after_s=1.0, read_timeout_s=2.0, open_timeout_s=3.0,
                                   reopen_first_s=0.5, reopen_max_s=8.0, reopen_factor=2.0)


class CameraNode(object):
    """Frames of `source` -> Image on `publisher` (and CameraInfo on info_publisher when
    there is a calibration). open_source: source -> a capture with read(), set(),
    release(), or None when it cannot be opened (cv2 by default); log: (level, message)
    with level "info", "warn" or "error"; clock: () -> rospy.Time; calibration: a
    calibration_file.Calibration or None; calibration_name: its file, as shown."""

    def __init__(self, source, frame_id, publisher, clock, log, open_source=open_capture,
                 info_publisher=None, calibration=None, calibration_name="",
                 settings=DEFAULT_SETTINGS):
        self.source = source
        self.frame_id = frame_id
        self.publisher = publisher
        self.info_publisher = info_publisher
        self.clock = clock
        self.log = log
        self.open_source = open_source
        self.calibration = calibration
        self.calibration_name = calibration_name
        self.calibrated = calibration is not None
        self.settings = settings
        self.capture = None
        self.complained = False
        self.backoff = stream.Backoff(settings.reopen_first_s, settings.reopen_max_s,
                                      settings.reopen_factor)
        self.freshness = None          # made at the first step, on the node's clock
        self.retry_in = 0.0
        self.published = 0
        self.size_problem = ""         # frames of another size than the calibration's
        self.frame_size = None
        if calibration is None:
            self.log("warn", "camera %s: no calibration (~camera_info_url empty): the image "
                             "is shown without camera/camera_info, the overlay is off" % source)

    def network(self):
        return stream.is_network(self.source)

    def now(self):
        return self.clock().to_sec()

    def fresh(self, now):
        """The Freshness watch, started at the first frame or check: a source that never
        delivers is stale stale_after_s after the node began watching."""
        if self.freshness is None:
            self.freshness = stream.Freshness(self.settings.stale_after_s, now)
        return self.freshness

    def step(self):
        """Opens the source if needed and publishes one frame. Returns True if a frame
        was published, False if the caller should wait (retry_in, when capture is None)
        or try again."""
        if self.capture is None:
            self.capture = self.open_source(self.source)
            if self.capture is None:
                if not self.complained:
                    self.log("error", "camera %s cannot be opened: %s" % (self.source, (
                        "is the camera on the network, and the URL right?" if self.network()
                        else "is it plugged in, and may this user read it (video group)?")))
                    self.complained = True
                self.retry_in = self.backoff.delay() if self.network() else RETRY_S
                return False
            self.log("info", "camera %s open" % self.source)
            self.complained = False
        ok, frame = self.capture.read()
        if not ok:
            if camera.is_device(self.source) or self.network():
                self.log("warn", "camera %s stopped delivering frames; reopening" % self.source)
                self.capture.release()
                self.capture = None
                self.retry_in = self.backoff.delay() if self.network() else RETRY_S
            else:
                self.capture.set(cv2.CAP_PROP_POS_FRAMES, 0)   # a file: start it again
            return False
        self.publish(frame)
        return True

    def publish(self, frame):
        stamp = self.clock()
        back = self.fresh(stamp.to_sec()).frame(stamp.to_sec())
        if back is not None:
            self.log("info", "camera %s delivers frames again, after %.1f s" % (self.source, back))
        self.backoff.reset()
        fields = camera.image_fields(frame)
        message = Image(height=fields.height, width=fields.width, encoding=fields.encoding,
                        is_bigendian=0, step=fields.step, data=fields.data)
        message.header.stamp = stamp
        message.header.frame_id = self.frame_id
        self.publisher.publish(message)
        self.published += 1
        self.publish_info(message.header, fields.width, fields.height)

    def publish_info(self, header, width, height):
        """The calibration under the image's header, unless it is for another size (its
        K and P are in another resolution's pixels: an overlay would be misplaced)."""
        if not self.calibrated:
            return
        problem = calibration_file.size_problem(self.calibration, width, height)
        if problem != self.size_problem:
            if problem:
                self.log("error", "camera %s: %s (%s): camera/camera_info not published, the "
                                  "overlay is off" % (self.source, problem, self.calibration_name))
            self.size_problem = problem
        if problem:
            return
        info = camera_info_message(self.calibration)    # a message of its own per frame
        info.header = header
        self.info_publisher.publish(info)

    def check_stale(self):
        """Says once (a log line) when the source turns stale. Call it from a timer: a
        blocked read cannot."""
        now = self.now()
        if self.fresh(now).newly_stale(now):
            age = self.freshness.age(now)
            why = ("no frame yet after %.1f s" % (now - self.freshness.start) if age is None
                   else "no frame for %.1f s" % age)
            self.log("error", "camera %s: %s: stale, no picture is published until frames "
                              "come again" % (self.source, why))

    def status(self):
        """(level, message, [(key, value)]) of the "Camera" diagnostic."""
        now = self.now()
        age = self.fresh(now).age(now)
        values = [("source", self.source), ("frame_id", self.frame_id),
                  ("frames published", str(self.published)),
                  ("last frame age (s)", "none yet" if age is None else "%.2f" % age),
                  ("calibration", self.calibration_name or "none")]
        if self.freshness.stale(now):
            return (DiagnosticStatus.ERROR,
                    "stale: no frame yet" if age is None else "stale: last frame %.1f s ago" % age,
                    values + [("next reopen in (s)", "%.1f" % self.retry_in)])
        if self.size_problem:
            return DiagnosticStatus.ERROR, self.size_problem + ": overlay off", values
        if not self.calibrated:
            return DiagnosticStatus.WARN, "no calibration: overlay off", values
        return DiagnosticStatus.OK, "live, calibrated", values


def read_calibration(url):
    """(Calibration or None, its file as shown); DataFileError (one line) if bad."""
    path = calibration_file.path_of(url)
    if not path:
        return None, ""
    return calibration_file.read(path), path


def wait(seconds):
    """Sleeps, but ends at shutdown: a backoff of 8 s must not hold Ctrl-C up."""
    deadline = time.monotonic() + seconds
    while not rospy.is_shutdown() and time.monotonic() < deadline:
        time.sleep(min(0.1, max(0.0, deadline - time.monotonic())))


def main():
    rospy.init_node("raptor_camera")
    watch_master()
    source = str(rospy.get_param("~device", "/dev/video0"))
    # Both files and the rate before anything runs: a bad one stops the node with its one
    # line (and under roslaunch keeps it down, saying so on /diagnostics, rather than
    # respawning).
    try:
        settings = stream.settings()
        calibration, calibration_name = read_calibration(
            str(rospy.get_param("~camera_info_url", "")))
        rate_hz = parameters.positive_number("~rate", 15.0)
    except (DataFileError, parameters.BadParameter) as error:
        sys.stderr.write("raptor_camera: %s\n" % error)
        return reporting.stay_down(str(error), hardware_id=source)
    log = {"info": rospy.loginfo, "warn": rospy.logwarn, "error": rospy.logerr}
    node = CameraNode(source, rospy.get_param("~frame_id", "camera_optical_frame"),
                      rospy.Publisher("camera/image_raw", Image, queue_size=2), rospy.Time.now,
                      lambda level, message: log[level](message),
                      open_source=lambda s: open_capture(s, settings),
                      info_publisher=rospy.Publisher("camera/camera_info", CameraInfo,
                                                     queue_size=2),
                      calibration=calibration, calibration_name=calibration_name,
                      settings=settings)

    def camera_status(status):
        level, message, values = node.status()
        status.summary(level, message)
        for key, value in values:
            status.add(key, value)
        return status
    reporting.start(source, [("Camera", camera_status)])
    rospy.Timer(rospy.Duration(0.1), lambda _: node.check_stale())

    def capture():
        """One frame; the rate's sleep after it only when the read did not wait itself."""
        if not node.step():
            if node.capture is None:
                wait(node.retry_in)
            return False
        return not node.network()    # a stream's read() waits for its next frame
    running.rate_loop(rate_hz, capture)
    return 0


if __name__ == "__main__":
    sys.exit(main())

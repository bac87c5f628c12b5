"""Camera frames (OpenCV BGR arrays) as the fields of a sensor_msgs/Image. No ROS.

Debian's image_publisher ships without its nodelet description and does not load, so
raptor_camera reads the device, a network stream or a video file with OpenCV itself
(thesis 5.2.6; docs/camera.md).
"""
import collections

import numpy as np

ImageFields = collections.namedtuple("ImageFields", "height width encoding step data")


def image_fields(frame):
    """bgr8 for colour frames, mono8 for grey ones."""
    frame = np.ascontiguousarray(frame)
    if frame.ndim == 2:
        return ImageFields(frame.shape[0], frame.shape[1], "mono8", frame.shape[1],
                           frame.tobytes())
    if frame.ndim == 3 and frame.shape[2] == 3:
        return ImageFields(frame.shape[0], frame.shape[1], "bgr8", 3 * frame.shape[1],
                           frame.tobytes())
    raise ValueError("unsupported frame shape %s" % (frame.shape,))


def is_device(source):
    """A V4L2 device (/dev/video0, or its number) rather than a file to loop."""
    return source.isdigit() or source.startswith("/dev/")

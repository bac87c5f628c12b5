"""The camera panel's rospy side: the picture with its stamp, its camera_info, and where
each link of the arm is in the picture's frame at the picture's time (tf).

    camera/image_raw      sensor_msgs/Image       the picture (header.stamp: when read)
    camera/camera_info    sensor_msgs/CameraInfo  its calibration (image_transport's
                                                  sibling topic of the image)
    /tf, /tf_static                               the links in header.frame_id
                                                  (camera_optical_frame)

Callbacks only store the newest message (rospy's threads); drain() runs in the GUI
thread, decodes nothing new twice, and looks the links up in tf at the picture's stamp,
so that the drawn arm is the arm of that picture, as rviz's Camera display draws it: a
picture 0.3 s old shows the arm of 0.3 s ago, and the age says so. When tf has no pose
at that stamp yet (the image came before the joints' tf), the newest is used and the
view says so (tf_at_stamp False).

Without camera_info, or with one for another size, the view has no drawing and says why
(overlay_note); the panel then shows the picture only.
"""
import collections
import threading

import rospy
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image

from raptor_viz.camera import projection
from raptor_viz.console import image as image_data
from raptor_viz.model import urdf_model
from raptor_viz.nodes.tf_buffer import CheckedBuffer

CameraView = collections.namedtuple(
    "CameraView", "pixels encoding width height received error stamp drawing overlay_note "
                  "tf_at_stamp")
CameraView.__doc__ = """ros_bridge.CameraFrame's fields (pixels, encoding, width, height,
received, error) and: stamp, the picture's header.stamp (s, 0 if unstamped); drawing, an
image.ArmDrawing or None; overlay_note, why there is no drawing ('' when there is);
tf_at_stamp, whether the links were found at the stamp (False: the newest tf)."""


def info_topic(image_topic):
    """image_transport's camera_info topic beside an image topic."""
    namespace = image_topic.rsplit("/", 1)[0] if "/" in image_topic else ""
    return (namespace + "/" if namespace else "") + "camera_info"


class CameraBridge(object):
    """Subscribes the picture and its camera_info; drain() gives the newest CameraView."""

    def __init__(self, image_topic="camera/image_raw", description_param="robot_description",
                 tf_buffer=None, subscribe=rospy.Subscriber, model=None):
        """model: a urdf_model.UrdfModel (default: parsed from description_param);
        tf_buffer: a tf2_ros.Buffer (default: one of its own with a listener, which
        refuses what would end the console or cut an arm frame off the arm:
        nodes.tf_buffer.CheckedBuffer with the model's tree)."""
        self.image_topic = image_topic
        self._lock = threading.Lock()
        self._image = None
        self._info = None
        self._view = None
        self.links = None
        self.links_error = ""
        try:
            if model is None:
                model = urdf_model.UrdfModel(rospy.get_param(description_param))
            self.links = image_data.arm_links(model)
        except (KeyError, ValueError, rospy.ROSException) as error:
            model = None
            self.links_error = "no %s to draw the arm from (%s)" % (description_param, error)
        self._buffer = tf_buffer
        self._listener = None
        if self._buffer is None:
            # debug=False: no tf2_frames service of the console's
            self._buffer = CheckedBuffer(debug=False, urdf=model)
            self._listener = tf2_ros.TransformListener(self._buffer)
        self._subscribers = [
            subscribe(image_topic, Image, self._on_image, queue_size=1, buff_size=2 ** 24),
            subscribe(info_topic(image_topic), CameraInfo, self._on_info, queue_size=1)]

    def _on_image(self, message):
        with self._lock:
            self._image = (message, rospy.get_time())

    def _on_info(self, message):
        with self._lock:
            self._info = message

    def _origins(self, frame, stamp):
        """name -> origin of each link in frame at stamp (or at the newest tf), and whether
        it was at stamp."""
        origins = {}
        at_stamp = True
        for link in self.links.chain + self.links.jaws:
            for when in ((stamp, rospy.Time(0)) if at_stamp else (rospy.Time(0),)):
                try:
                    moved = self._buffer.lookup_transform(frame, link, when)
                except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                        tf2_ros.ExtrapolationException):
                    if when == stamp:
                        at_stamp = False
                    continue
                t = moved.transform.translation
                origins[link] = (t.x, t.y, t.z)
                break
        return origins, at_stamp

    def drain(self):
        """The newest CameraView (the same object until a new picture comes), or None."""
        with self._lock:
            newest, info = self._image, self._info
        if newest is None:
            return None
        message, received = newest
        if self._view is not None and self._view[0] is message:
            return self._view[1]
        pixels, error = image_data.pixels_of(message)
        drawing, note, at_stamp = None, "", True
        if self.links is None:
            note = self.links_error
        elif info is None:
            note = "no camera_info on %s: overlay off" % info_topic(self.image_topic)
        else:
            try:
                camera = projection.camera_model(info)
                if (camera.width, camera.height) != (message.width, message.height):
                    raise projection.CameraModelError(
                        "camera_info is for %dx%d pixels, the picture is %dx%d"
                        % (camera.width, camera.height, message.width, message.height))
                origins, at_stamp = self._origins(message.header.frame_id,
                                                  message.header.stamp)
                if not origins:
                    note = "no tf from the arm to %s: overlay off" % message.header.frame_id
                else:
                    drawing = image_data.arm_drawing(self.links, origins, camera)
            except projection.CameraModelError as problem:
                note = "%s: overlay off" % problem
        view = CameraView(pixels, message.encoding, message.width, message.height, received,
                          error, message.header.stamp.to_sec(), drawing, note, at_stamp)
        self._view = (message, view)
        return view

    def close(self):
        for subscriber in self._subscribers:
            subscriber.unregister()

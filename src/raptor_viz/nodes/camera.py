"""raptor_camera: a camera device or a video file as sensor_msgs/Image on camera/image_raw.

Params: ~device (/dev/video0, a number, or a video file, which is looped), ~rate (Hz, 15),
~frame_id (camera). A missing device gives one clear line and is retried.
"""
import time

import cv2
import rospy
from sensor_msgs.msg import Image

from raptor_viz.display import camera

RETRY_S = 1.0


def open_capture(source):
    capture = cv2.VideoCapture(int(source) if source.isdigit() else source)
    return capture if capture.isOpened() else None


def main():
    rospy.init_node("raptor_camera")
    source = str(rospy.get_param("~device", "/dev/video0"))
    frame_id = rospy.get_param("~frame_id", "camera")
    publisher = rospy.Publisher("camera/image_raw", Image, queue_size=2)
    rate = rospy.Rate(float(rospy.get_param("~rate", 15.0)))
    capture, complained = None, False
    while not rospy.is_shutdown():
        if capture is None:
            capture = open_capture(source)
            if capture is None:
                if not complained:
                    rospy.logerr("camera %s cannot be opened: is it plugged in, and may this "
                                 "user read it (video group)?", source)
                    complained = True
                time.sleep(RETRY_S)
                continue
            rospy.loginfo("camera %s open", source)
            complained = False
        ok, frame = capture.read()
        if not ok:
            if camera.is_device(source):
                rospy.logwarn("camera %s stopped delivering frames; reopening", source)
                capture.release()
                capture = None
            else:
                capture.set(cv2.CAP_PROP_POS_FRAMES, 0)   # a file: start it again
            continue
        fields = camera.image_fields(frame)
        message = Image(height=fields.height, width=fields.width, encoding=fields.encoding,
                        is_bigendian=0, step=fields.step, data=fields.data)
        message.header.stamp = rospy.Time.now()
        message.header.frame_id = frame_id
        publisher.publish(message)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()

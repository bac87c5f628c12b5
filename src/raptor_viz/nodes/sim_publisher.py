"""The thesis's Code 5.7 publisher: sensor_msgs/JointState straight onto /raptor, no serial.

Params: ~rate (Hz, default 100, as Code 5.7), ~motion (chapter6 | code_5_7 | sweep:<joint>,
default chapter6; see raptor_viz.sim.motions).
"""
import rospy
from sensor_msgs.msg import JointState

from raptor_viz.model import joints, kinematics
from raptor_viz.sim import motions


def main():
    rospy.init_node("raptor_sim_publisher")
    rate_hz = float(rospy.get_param("~rate", 100.0))
    trajectory = motions.motion(rospy.get_param("~motion", "chapter6"),
                                joints.load())
    publisher = rospy.Publisher("raptor", JointState, queue_size=10)
    start = rospy.Time.now()
    rate = rospy.Rate(rate_hz)
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        message = JointState(name=list(kinematics.ARM_JOINTS),
                             position=trajectory((now - start).to_sec()))
        message.header.stamp = now
        publisher.publish(message)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()

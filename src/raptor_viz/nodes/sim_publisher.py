"""raptor_sim_publisher: the thesis's Code 5.7 publisher, sensor_msgs/JointState straight
onto /raptor, no serial link.

Every joint of the registry is sent, the jaw too (it opens and closes, as the
emulator's): a joint without tf would be drawn at the fixed frame, under the base.

Params: ~rate (Hz, default 100, as Code 5.7), ~motion (chapter6 | code_5_7 | sweep:<joint>,
default chapter6; see raptor_viz.sim.motions).
"""
import sys

import rospy
from sensor_msgs.msg import JointState

from raptor_viz.model import joints
from raptor_viz.model.data_errors import DataFileError
from raptor_viz.nodes import parameters, reporting, running
from raptor_viz.nodes.master_watch import watch_master
from raptor_viz.sim import motions


class SimPublisher(object):
    """trajectory: t (s) -> the six arm joints' values; publisher: takes JointState;
    registry: the joints (model.joints), default the package's."""

    def __init__(self, trajectory, publisher, start, registry=None):
        self.trajectory = trajectory
        self.publisher = publisher
        self.start = start
        self.registry = joints.load() if registry is None else registry

    def publish(self, now):
        """The arm at ROS time `now`, stamped `now`: every joint."""
        message = JointState(name=list(self.registry.names), position=motions.full_pose(
            self.trajectory, self.registry, (now - self.start).to_sec()))
        message.header.stamp = now
        self.publisher.publish(message)
        return message


def main():
    rospy.init_node("raptor_sim_publisher")
    watch_master()
    try:
        rate_hz = parameters.positive_number("~rate", 100.0)
        registry = joints.load()
        motion = str(rospy.get_param("~motion", "chapter6"))
        try:
            motions.check_name(motion)
        except ValueError as error:
            raise parameters.BadParameter("~motion: %s" % error) from None
    except (parameters.BadParameter, DataFileError) as error:
        sys.stderr.write("raptor_sim_publisher: %s\n" % error)
        return reporting.stay_down(str(error))
    trajectory = motions.motion(motion, registry)
    node = SimPublisher(trajectory, rospy.Publisher("raptor", JointState, queue_size=10),
                        rospy.Time.now())

    def publish():
        node.publish(rospy.Time.now())
        return True
    running.rate_loop(rate_hz, publish)
    return 0


if __name__ == "__main__":
    sys.exit(main())

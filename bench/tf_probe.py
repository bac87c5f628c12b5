#!/usr/bin/env python3
"""The latency benchmark's ROS node: when each /tf message and each joint state arrives.

  tf_probe.py OUT.json [--joint-topic raptor] [--joint-topic joint_states] ...

Subscribes to /tf and to each joint topic with tcp_nodelay and unbounded queues, and
notes for every message the wall time (time.time(), the clock of the emulator's
host_time) at which its callback starts, and its stamp; for joint states also the
values of the arm's seven joints, by name. On shutdown (SIGINT) it writes all of it as
JSON to OUT.json (via OUT.json.part, renamed when complete). Writes OUT.json.ready once
subscribed.
"""
import argparse
import json
import os
import sys
import time

import rospy
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from raptor_viz.model import joints

JOINTS = joints.load().names


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--joint-topic", action="append", default=[])
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("bench_tf_probe", disable_signals=False)
    tf_seen = []          # (receive time, stamp ns)
    joints_seen = {topic: [] for topic in args.joint_topic}

    def on_tf(message):
        now = time.time()
        if message.transforms:
            stamp = message.transforms[0].header.stamp
            tf_seen.append((now, stamp.secs * 1000000000 + stamp.nsecs))

    def on_joints(message, topic):
        now = time.time()
        index = {name: i for i, name in enumerate(message.name)}
        try:
            values = [message.position[index[name]] for name in JOINTS]
        except (KeyError, IndexError):
            return
        stamp = message.header.stamp
        joints_seen[topic].append((now, stamp.secs * 1000000000 + stamp.nsecs, values))

    rospy.Subscriber("/tf", TFMessage, on_tf, queue_size=None, tcp_nodelay=True)
    for topic in args.joint_topic:
        rospy.Subscriber(topic, JointState, on_joints, callback_args=topic, queue_size=None,
                         tcp_nodelay=True)
    with open(args.out + ".ready", "w") as stream:
        stream.write("ok\n")
    rospy.spin()
    with open(args.out + ".part", "w") as stream:
        json.dump({"tf": tf_seen, "joints": joints_seen}, stream)
    os.replace(args.out + ".part", args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

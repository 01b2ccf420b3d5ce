#!/usr/bin/env python3
"""make_test_bag.py OUT.bag [--one-joint-state-topic]: a ROS 1 bag written with Debian's
python3-rosbag for the `estbench apply -i BAG` tests. /joint_states: 120 sensor_msgs/JointState
messages at 50 Hz of six joints moving as sines plus seeded uniform noise (+-0.01 rad), with
two gaps (header.seq jumps of 3 and 1 lost messages, stamps jumping alike) and arrival jitter
in the record times; /gripper/joint_states: a second JointState topic (three finger joints),
left out with --one-joint-state-topic; /chatter: a std_msgs/String topic. Same bytes each run
of the same arguments: the values come from a fixed seed."""

import math
import random
import sys

import rosbag
import rospy
from sensor_msgs.msg import JointState
from std_msgs.msg import String

EPOCH_NS = 1_700_000_000_000_000_123
PERIOD_NS = 20_000_000
LOST = {40: 3, 85: 1}  # before message k, this many are lost


def ros_time(ns):
    return rospy.Time(ns // 1_000_000_000, ns % 1_000_000_000)


def main():
    out = sys.argv[1]
    one_topic = "--one-joint-state-topic" in sys.argv[2:]
    noise = random.Random(20261216)
    names = ["j2n6s300_joint_%d" % j for j in range(1, 7)]
    with rosbag.Bag(out, "w") as bag:
        step = 0
        for k in range(120):
            step += 1 + LOST.get(k, 0)
            stamp = EPOCH_NS + step * PERIOD_NS
            t = step * PERIOD_NS / 1e9
            message = JointState()
            message.header.seq = step
            message.header.stamp = ros_time(stamp)
            message.header.frame_id = ""
            message.name = names
            message.position = [0.3 * (j + 1) * math.sin(2 * math.pi * 0.5 * t + j)
                                 + noise.uniform(-0.01, 0.01) for j in range(6)]
            message.velocity = []
            message.effort = []
            bag.write("/joint_states", message, ros_time(stamp + noise.randrange(20_000, 900_000)))
            if not one_topic and k % 2 == 0:
                gripper = JointState()
                gripper.header.seq = k // 2
                gripper.header.stamp = ros_time(stamp + 1000)
                gripper.name = ["finger_1", "finger_2", "finger_3"]
                gripper.position = [0.1, 0.2, 0.3]
                bag.write("/gripper/joint_states", gripper, ros_time(stamp + 2_000_000))
            if k % 10 == 0:
                bag.write("/chatter", String(data="message %d" % k), ros_time(stamp + 3_000_000))


if __name__ == "__main__":
    main()

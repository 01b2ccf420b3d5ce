#include "input/rosbag_test_writer.hpp"

#include <rosbag/bag.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>

namespace estbench::testing {

namespace {

ros::Time from_ns(std::uint64_t ns) {
    ros::Time time;
    time.fromNSec(ns);
    return time;
}

}  // namespace

void write_test_bag(const std::string& file, const std::vector<TestTopic>& topics) {
    rosbag::Bag bag;
    bag.open(file, rosbag::bagmode::Write);
    for (const TestTopic& topic : topics) {
        for (const TestJointState& state : topic.joint_states) {
            sensor_msgs::JointState message;
            message.header.seq = state.seq;
            message.header.stamp = from_ns(state.stamp_ns);
            message.name = state.names;
            message.position = state.positions_rad;
            message.velocity = state.velocities_rad_s;
            bag.write(topic.name, from_ns(state.receipt_ns), message);
        }
        for (std::size_t k = 0; k < topic.strings.size(); ++k) {
            std_msgs::String message;
            message.data = topic.strings[k];
            bag.write(topic.name, from_ns(1'000'000'000ull * (k + 1)), message);
        }
    }
    bag.close();
}

}  // namespace estbench::testing

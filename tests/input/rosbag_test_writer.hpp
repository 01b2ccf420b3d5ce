// Writes small ROS 1 bags for the bag reader tests with the rosbag C++ API (the same library
// the reader uses, in write mode). Standard types only: rosbag_test_writer.cpp, the one file
// that includes ROS headers, is compiled as C++17 (see core/input/rosbag_messages.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace estbench::testing {

struct TestJointState {
    std::uint32_t seq = 0;
    std::uint64_t stamp_ns = 0;    // header.stamp
    std::uint64_t receipt_ns = 0;  // the bag's record time
    std::vector<std::string> names;
    std::vector<double> positions_rad;
    std::vector<double> velocities_rad_s;  // usually empty
};

struct TestTopic {
    std::string name;
    std::vector<TestJointState> joint_states;  // a sensor_msgs/JointState topic, or
    std::vector<std::string> strings;          // a std_msgs/String topic (stamped 1 s apart)
};

// Writes the topics into a new bag at `file`.
void write_test_bag(const std::string& file, const std::vector<TestTopic>& topics);

}  // namespace estbench::testing

// The CSV targets link core/input, whose bag reader calls these two functions of
// rosbag_messages.cpp. That file needs the ROS 1 headers and libraries (C++17, pluginlib, ...),
// which the fuzz build does not pull in: bags are not among the fuzzed readers, and the CSV
// targets name their format, so read_position_log never reaches them. Should a change make it
// do so, the throw says why instead of a link error or a silent pass.
#include "input/rosbag_messages.hpp"

#include <stdexcept>

namespace estbench {

std::vector<BagTopic> read_bag_topics(const std::string&) {
    throw std::runtime_error("ROS 1 bags are not read in the fuzz build (fuzz/bag_access_absent.cpp)");
}

std::vector<BagJointState> read_bag_joint_states(const std::string&, const std::string&) {
    throw std::runtime_error("ROS 1 bags are not read in the fuzz build (fuzz/bag_access_absent.cpp)");
}

}  // namespace estbench

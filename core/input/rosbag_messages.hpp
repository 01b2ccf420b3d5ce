// The one door to ROS 1 bags (Debian's rosbag_storage and sensor_msgs): the topics of a bag and
// the sensor_msgs/JointState messages of one topic, as plain data. Only rosbag_messages.cpp
// includes ROS headers: their generated message classes need C++17 (std::allocator<void>::rebind
// is gone in C++20), so that file is compiled as C++17 in a library of its own, and this header
// holds standard types only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace estbench {

struct BagTopic {
    std::string name;      // e.g. "/joint_states"
    std::string datatype;  // e.g. "sensor_msgs/JointState"
    std::size_t message_count = 0;
};

// One sensor_msgs/JointState message, velocities and efforts left out.
struct BagJointState {
    std::uint32_t seq = 0;         // header.seq
    std::uint64_t stamp_ns = 0;    // header.stamp (ns since the epoch): when it was measured
    std::uint64_t receipt_ns = 0;  // the bag's record time (ns since the epoch): when it arrived
    std::vector<std::string> names;
    std::vector<double> positions_rad;
};

// Every topic of the bag, by name. Throws std::runtime_error (the library's words) when the
// file cannot be opened or read as a ROS 1 bag.
std::vector<BagTopic> read_bag_topics(const std::string& file);

// The JointState messages on `topic`, in recording order (as `rostopic echo -b` reads them).
// Throws std::runtime_error when the bag cannot be read, or when a message on the topic is not
// a sensor_msgs/JointState of the definition these headers know (its 1-based index is named).
std::vector<BagJointState> read_bag_joint_states(const std::string& file, const std::string& topic);

}  // namespace estbench

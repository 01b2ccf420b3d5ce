#include "input/rosbag_messages.hpp"

#include <rosbag/bag.h>
#include <rosbag/query.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>

#include <map>
#include <stdexcept>

namespace estbench {

namespace {

// A message of the wrong type: its text is already complete (ROS's own exceptions are
// std::runtime_errors too, and get context added).
struct WrongMessageType : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void open_for_reading(rosbag::Bag& bag, const std::string& file) {
    try {
        bag.open(file, rosbag::bagmode::Read);
    } catch (const std::exception& error) {
        throw std::runtime_error("cannot read it as a ROS 1 bag: " + std::string(error.what()));
    }
}

}  // namespace

std::vector<BagTopic> read_bag_topics(const std::string& file) {
    rosbag::Bag bag;
    open_for_reading(bag, file);
    try {
        std::map<std::string, BagTopic> topics;
        rosbag::View view(bag);
        for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
            BagTopic& topic = topics[connection->topic];
            topic.name = connection->topic;
            if (topic.datatype.empty()) topic.datatype = connection->datatype;
        }
        for (auto& [name, topic] : topics)
            topic.message_count = rosbag::View(bag, rosbag::TopicQuery(name)).size();
        std::vector<BagTopic> result;
        for (auto& [name, topic] : topics) result.push_back(topic);
        return result;
    } catch (const std::exception& error) {
        throw std::runtime_error("cannot read its index: " + std::string(error.what()));
    }
}

std::vector<BagJointState> read_bag_joint_states(const std::string& file,
                                                 const std::string& topic) {
    rosbag::Bag bag;
    open_for_reading(bag, file);
    std::vector<BagJointState> messages;
    try {
        rosbag::View view(bag, rosbag::TopicQuery(topic));
        for (const rosbag::MessageInstance& instance : view) {
            const auto message = instance.instantiate<sensor_msgs::JointState>();
            if (!message)
                throw WrongMessageType(
                    "message " + std::to_string(messages.size() + 1) + " on " + topic + " is a " +
                    instance.getDataType() + " (md5 " + instance.getMD5Sum() +
                    "), not the sensor_msgs/JointState these headers define");
            BagJointState state;
            state.seq = message->header.seq;
            state.stamp_ns = message->header.stamp.toNSec();
            state.receipt_ns = instance.getTime().toNSec();
            state.names.assign(message->name.begin(), message->name.end());
            state.positions_rad.assign(message->position.begin(), message->position.end());
            messages.push_back(std::move(state));
        }
    } catch (const WrongMessageType&) {
        throw;
    } catch (const std::exception& error) {
        throw std::runtime_error("cannot read message " + std::to_string(messages.size() + 1) +
                                 " on " + topic + ": " + error.what());
    }
    return messages;
}

}  // namespace estbench

// ROS 1 bags: the sensor_msgs/JointState messages of one topic as a PositionLog.
//   topic: the one named, else the bag's one JointState topic (an error lists them when there
//          are several, or lists every topic when there is none);
//   joints: the ones named, in that order, else every joint in the first message's order;
//   times: header.stamp (when the joints were measured), or with receipt_time the bag's
//          record time; either way relative to the first message's, as for rostopic CSV logs;
//   gaps: a forward jump in header.seq is a dropped message, as in the rostopic CSV reader.
// A message whose joint set differs from the first message's, whose positions do not match
// its names, that holds a non-finite position, or whose time does not come after the
// previous one, is an error naming its 1-based index in recording order.
#include "input/log_readers.hpp"
#include "input/rosbag_messages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace estbench {

namespace {

constexpr const char* kJointState = "sensor_msgs/JointState";

std::string list_text(const std::vector<std::string>& items) {
    std::string text;
    for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
    return text.empty() ? "none" : text;
}

std::string topic_list(const std::vector<BagTopic>& topics, bool with_types) {
    std::vector<std::string> items;
    for (const BagTopic& t : topics)
        items.push_back(t.name + (with_types ? " (" + t.datatype + ")" : "") + ", " +
                        std::to_string(t.message_count) + " messages");
    return list_text(items);
}

std::string choose_topic(const std::filesystem::path& file, const std::vector<BagTopic>& topics,
                         const std::string& wanted) {
    std::vector<BagTopic> joint_states;
    for (const BagTopic& t : topics)
        if (t.datatype == kJointState) joint_states.push_back(t);
    auto fail = [&](const std::string& problem) { throw LogReadError(file, 0, 0, "", problem); };
    if (!wanted.empty()) {
        const auto found = std::find_if(topics.begin(), topics.end(),
                                        [&](const BagTopic& t) { return t.name == wanted; });
        if (found == topics.end())
            fail("no topic " + wanted + "; its sensor_msgs/JointState topics: " +
                 topic_list(joint_states, false) + " (all topics: " + topic_list(topics, true) + ")");
        if (found->datatype != kJointState)
            fail("topic " + wanted + " carries " + found->datatype + ", not " + kJointState +
                 "; its JointState topics: " + topic_list(joint_states, false));
        return wanted;
    }
    if (joint_states.size() == 1) return joint_states.front().name;
    if (joint_states.empty())
        fail(std::string("no ") + kJointState + " topic in the bag (its topics: " +
             topic_list(topics, true) + ")");
    fail("the bag has " + std::to_string(joint_states.size()) + " " + kJointState +
         " topics; choose one with --topic: " + topic_list(joint_states, false));
    return {};
}

// For each selected joint, its index in a message with the first message's names.
std::vector<std::size_t> select_joints(const std::filesystem::path& file, const std::string& topic,
                                       const std::vector<std::string>& names,
                                       const std::vector<std::string>& wanted) {
    std::map<std::string, std::size_t> index_of;
    for (std::size_t k = 0; k < names.size(); ++k)
        if (!index_of.emplace(names[k], k).second)
            throw LogReadError(file, 0, 0, "", "message 1 on " + topic + " names joint '" +
                                                   names[k] + "' twice");
    std::vector<std::size_t> selected;
    if (wanted.empty()) {
        for (std::size_t k = 0; k < names.size(); ++k) selected.push_back(k);
        return selected;
    }
    if (names.empty())
        throw LogReadError(file, 0, 0, "", "message 1 on " + topic +
                                               " names no joints, so --joints cannot select any");
    for (const std::string& name : wanted) {
        const auto found = index_of.find(name);
        if (found == index_of.end())
            throw LogReadError(file, 0, 0, "", "no joint '" + name + "' on " + topic +
                                                   "; its joints: " + list_text(names));
        if (std::count(wanted.begin(), wanted.end(), name) > 1)
            throw LogReadError(file, 0, 0, "", "joint '" + name + "' is selected twice");
        selected.push_back(found->second);
    }
    return selected;
}

}  // namespace

LoadedLog read_rosbag_log(const std::filesystem::path& file, const LogReadOptions& options) {
    auto fail = [&](const std::string& problem) { throw LogReadError(file, 0, 0, "", problem); };
    std::vector<BagTopic> topics;
    std::vector<BagJointState> messages;
    std::string topic;
    try {
        topics = read_bag_topics(file.string());
        topic = choose_topic(file, topics, options.topic);
        messages = read_bag_joint_states(file.string(), topic);
    } catch (const LogReadError&) {
        throw;
    } catch (const std::exception& error) {
        fail(error.what());
    }
    if (messages.empty()) fail("no messages on " + topic);

    LoadedLog loaded;
    loaded.format = LogFormat::rosbag;
    loaded.topic = topic;
    const std::vector<std::string>& first_names = messages.front().names;
    const std::vector<std::size_t> selected = select_joints(file, topic, first_names, options.joints);
    const std::size_t joints =
        first_names.empty() ? messages.front().positions_rad.size() : selected.size();
    if (joints == 0) fail("message 1 on " + topic + " has no joint positions");
    PositionLog& log = loaded.log;
    log.position_rad.joint_count = joints;
    log.joint_names = default_joint_names(joints);
    if (!first_names.empty())
        for (std::size_t j = 0; j < joints; ++j) log.joint_names[j] = first_names[selected[j]];

    std::vector<double> q(joints);
    std::vector<std::size_t> source(selected);  // index in this message of each selected joint
    const char* clock = options.receipt_time ? "record time" : "header stamp";
    for (std::size_t m = 0; m < messages.size(); ++m) {
        const BagJointState& message = messages[m];
        const std::string where = "message " + std::to_string(m + 1) + " of " +
                                  std::to_string(messages.size()) + " on " + topic;
        if (message.names != first_names) {
            // Same joints in another order are mapped by name; another joint set is an error.
            std::vector<std::string> sorted_first(first_names), sorted_now(message.names);
            std::sort(sorted_first.begin(), sorted_first.end());
            std::sort(sorted_now.begin(), sorted_now.end());
            if (sorted_first != sorted_now)
                fail(where + " carries the joints [" + list_text(message.names) +
                     "], but message 1 carries [" + list_text(first_names) +
                     "]; every message of a log must carry the same joints");
            for (std::size_t j = 0; j < joints; ++j)
                source[j] = static_cast<std::size_t>(
                    std::find(message.names.begin(), message.names.end(),
                              first_names[selected[j]]) - message.names.begin());
        } else {
            source = selected;
        }
        const std::size_t expected = first_names.empty() ? joints : message.names.size();
        if (message.positions_rad.size() != expected)
            fail(where + " has " + std::to_string(message.positions_rad.size()) +
                 " positions for " + std::to_string(expected) +
                 (first_names.empty() ? " joints (as message 1)" : " joint names"));
        for (std::size_t j = 0; j < joints; ++j) {
            q[j] = message.positions_rad[first_names.empty() ? j : source[j]];
            if (!std::isfinite(q[j]))
                fail(where + ": the position of joint '" + log.joint_names[j] + "' is " +
                     std::to_string(q[j]) + "; expected a finite number of radians");
        }

        const std::uint64_t time_ns = options.receipt_time ? message.receipt_ns : message.stamp_ns;
        if (time_ns > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
            fail(where + ": " + clock + " " + std::to_string(time_ns) + " ns is out of range");
        if (m == 0) loaded.time_origin_ns = static_cast<std::int64_t>(time_ns);
        const std::int64_t since_origin_ns = static_cast<std::int64_t>(time_ns) - loaded.time_origin_ns;
        if (m > 0) {
            const BagJointState& previous = messages[m - 1];
            const std::uint64_t previous_ns =
                options.receipt_time ? previous.receipt_ns : previous.stamp_ns;
            if (time_ns <= previous_ns)
                fail(where + ": " + clock + " " + std::to_string(time_ns) +
                     " ns is not after message " + std::to_string(m) + "'s " +
                     std::to_string(previous_ns) + " ns; sample times must strictly increase" +
                     (options.receipt_time ? "" : " (--receipt-time uses the record times)"));
        }

        // As in the rostopic CSV reader: only a forward jump of seq is a loss.
        std::uint32_t missed = 0;
        if (m > 0 && message.seq > messages[m - 1].seq + 1ull)
            missed = message.seq - messages[m - 1].seq - 1;
        log.time_s.push_back(static_cast<double>(since_origin_ns) / 1e9);
        log.position_rad.append(q.data());
        log.missed_samples.push_back(missed);
    }
    return loaded;
}

}  // namespace estbench

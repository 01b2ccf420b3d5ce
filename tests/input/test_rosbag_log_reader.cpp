// The ROS 1 bag reader on bags written by the tests (rosbag C++ API): topic choice, joints by
// name, header stamps and record times, seq gaps as missed samples, and every malformed
// message reported with its index; exact values throughout.
#include "input/read_position_log.hpp"
#include "input/rosbag_test_writer.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace estbench {
namespace {

using testing::ScratchDir;
using testing::TestJointState;
using testing::TestTopic;

constexpr std::uint64_t kEpochNs = 1'700'000'000'000'000'123ull;  // a realistic header stamp
constexpr std::uint64_t kPeriodNs = 20'000'000;                    // 50 Hz

// n messages of joints a, b, c: q_a = 0.1 k, q_b = -0.2 k, q_c = 1 + 0.01 k; seq from 1,
// received 5 us after their stamps.
std::vector<TestJointState> arm_states(std::size_t n) {
    std::vector<TestJointState> states;
    for (std::size_t k = 0; k < n; ++k) {
        TestJointState s;
        s.seq = static_cast<std::uint32_t>(k + 1);
        s.stamp_ns = kEpochNs + k * kPeriodNs;
        s.receipt_ns = s.stamp_ns + 5000;
        s.names = {"a", "b", "c"};
        s.positions_rad = {0.1 * k, -0.2 * k, 1.0 + 0.01 * k};
        states.push_back(s);
    }
    return states;
}

std::filesystem::path write_bag(const ScratchDir& dir, const std::vector<TestTopic>& topics) {
    const auto file = dir / "run.bag";
    testing::write_test_bag(file.string(), topics);
    return file;
}

std::string error_of(const std::filesystem::path& file, const LogReadOptions& options = {}) {
    try {
        read_position_log(file, LogFormat::automatic, options);
    } catch (const LogReadError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no LogReadError";
    return {};
}

TEST(RosbagLogReader, ReadsTheOneJointStateTopicBesideAnotherTopic) {
    ScratchDir dir;
    const auto file = write_bag(dir, {{"/joint_states", arm_states(4), {}},
                                      {"/chatter", {}, {"hello", "world"}}});
    const LoadedLog loaded = read_position_log(file);
    EXPECT_EQ(loaded.format, LogFormat::rosbag);
    EXPECT_EQ(loaded.topic, "/joint_states");
    EXPECT_EQ(loaded.time_origin_ns, static_cast<std::int64_t>(kEpochNs));
    const PositionLog& log = loaded.log;
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"a", "b", "c"}));
    ASSERT_EQ(log.sample_count(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(log.time_s[k], static_cast<double>(k * kPeriodNs) / 1e9);
        EXPECT_EQ(log.position_rad.at(k, 0), 0.1 * k);
        EXPECT_EQ(log.position_rad.at(k, 1), -0.2 * k);
        EXPECT_EQ(log.position_rad.at(k, 2), 1.0 + 0.01 * k);
        EXPECT_EQ(log.missed_samples[k], 0u);
    }
}

TEST(RosbagLogReader, SeqJumpsAreMissedSamplesAsInRostopicLogs) {
    ScratchDir dir;
    auto states = arm_states(5);
    states[2].seq = 5;  // 3 and 4 lost
    states[3].seq = 6;
    states[4].seq = 2;  // a restarted publisher: says nothing about losses
    const LoadedLog loaded = read_position_log(write_bag(dir, {{"/joint_states", states, {}}}));
    EXPECT_EQ(loaded.log.missed_samples, (std::vector<std::uint32_t>{0, 0, 2, 0, 0}));
}

TEST(RosbagLogReader, JointsByNameInTheOrderAsked) {
    ScratchDir dir;
    const auto file = write_bag(dir, {{"/joint_states", arm_states(3), {}}});
    LogReadOptions options;
    options.joints = {"c", "a"};
    const PositionLog log = read_position_log(file, LogFormat::rosbag, options).log;
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"c", "a"}));
    ASSERT_EQ(log.joint_count(), 2u);
    EXPECT_EQ(log.position_rad.at(2, 0), 1.0 + 0.01 * 2);
    EXPECT_EQ(log.position_rad.at(2, 1), 0.1 * 2);
}

TEST(RosbagLogReader, SameJointsInAnotherOrderAreMappedByName) {
    ScratchDir dir;
    auto states = arm_states(3);
    states[1].names = {"c", "a", "b"};
    states[1].positions_rad = {7.0, 8.0, 9.0};
    const PositionLog log = read_position_log(write_bag(dir, {{"/joint_states", states, {}}})).log;
    EXPECT_EQ(log.position_rad.at(1, 0), 8.0);
    EXPECT_EQ(log.position_rad.at(1, 1), 9.0);
    EXPECT_EQ(log.position_rad.at(1, 2), 7.0);
}

TEST(RosbagLogReader, ReceiptTimeOptionUsesTheRecordTimes) {
    ScratchDir dir;
    auto states = arm_states(3);
    for (auto& s : states) s.stamp_ns = 0;  // an unstamped publisher
    states[1].receipt_ns += 3000;           // arrival jitter
    const auto file = write_bag(dir, {{"/joint_states", states, {}}});
    const std::string stamped = error_of(file);
    EXPECT_NE(stamped.find("message 2 of 3 on /joint_states: header stamp 0 ns is not after "
                           "message 1's 0 ns"), std::string::npos) << stamped;
    EXPECT_NE(stamped.find("--receipt-time"), std::string::npos) << stamped;
    LogReadOptions options;
    options.receipt_time = true;
    const LoadedLog loaded = read_position_log(file, LogFormat::automatic, options);
    EXPECT_EQ(loaded.time_origin_ns, static_cast<std::int64_t>(kEpochNs + 5000));
    EXPECT_EQ(loaded.log.time_s,
              (std::vector<double>{0.0, static_cast<double>(kPeriodNs + 3000) / 1e9,
                                   static_cast<double>(2 * kPeriodNs) / 1e9}));
}

TEST(RosbagLogReader, UnnamedJointsAreReadByPosition) {
    ScratchDir dir;
    auto states = arm_states(2);
    for (auto& s : states) s.names.clear();
    const PositionLog log = read_position_log(write_bag(dir, {{"/joint_states", states, {}}})).log;
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"q1", "q2", "q3"}));
    EXPECT_EQ(log.position_rad.at(1, 1), -0.2);
}

TEST(RosbagLogReader, TopicChoiceErrorsListTheCandidates) {
    ScratchDir dir;
    auto gripper = arm_states(2);
    for (auto& s : gripper) s.names = {"f1", "f2", "f3"};
    const auto file = write_bag(dir, {{"/joint_states", arm_states(3), {}},
                                      {"/gripper/joint_states", gripper, {}},
                                      {"/chatter", {}, {"x"}}});
    const std::string two = error_of(file);
    EXPECT_NE(two.find("the bag has 2 sensor_msgs/JointState topics; choose one with --topic: "
                       "/gripper/joint_states, 2 messages, /joint_states, 3 messages"),
              std::string::npos) << two;
    LogReadOptions options;
    options.topic = "/gripper/joint_states";
    EXPECT_EQ(read_position_log(file, LogFormat::automatic, options).log.joint_names,
              (std::vector<std::string>{"f1", "f2", "f3"}));
    options.topic = "/joint_state";
    const std::string missing = error_of(file, options);
    EXPECT_NE(missing.find("no topic /joint_state; its sensor_msgs/JointState topics: "
                           "/gripper/joint_states"), std::string::npos) << missing;
    EXPECT_NE(missing.find("/chatter (std_msgs/String), 1 messages"), std::string::npos)
        << missing;
    options.topic = "/chatter";
    const std::string wrong = error_of(file, options);
    EXPECT_NE(wrong.find("topic /chatter carries std_msgs/String, not sensor_msgs/JointState"),
              std::string::npos) << wrong;
}

TEST(RosbagLogReader, ABagWithoutJointStatesListsItsTopics) {
    ScratchDir dir;
    const std::string error = error_of(write_bag(dir, {{"/chatter", {}, {"x", "y"}}}));
    EXPECT_NE(error.find("no sensor_msgs/JointState topic in the bag (its topics: /chatter "
                         "(std_msgs/String), 2 messages)"), std::string::npos) << error;
}

TEST(RosbagLogReader, UnknownOrRepeatedJointNames) {
    ScratchDir dir;
    const auto file = write_bag(dir, {{"/joint_states", arm_states(2), {}}});
    LogReadOptions options;
    options.joints = {"a", "elbow"};
    const std::string unknown = error_of(file, options);
    EXPECT_NE(unknown.find("no joint 'elbow' on /joint_states; its joints: a, b, c"),
              std::string::npos) << unknown;
    options.joints = {"b", "b"};
    EXPECT_NE(error_of(file, options).find("joint 'b' is selected twice"), std::string::npos);
}

TEST(RosbagLogReader, MalformedMessagesAreReportedWithTheirIndex) {
    struct Case {
        const char* name;
        void (*spoil)(std::vector<TestJointState>&);
        const char* words;
    };
    const Case cases[] = {
        {"joint set changes", [](auto& s) { s[3].names = {"a", "b", "d"}; },
         "message 4 of 5 on /joint_states carries the joints [a, b, d], but message 1 carries "
         "[a, b, c]"},
        {"a joint fewer", [](auto& s) { s[2].names = {"a", "b"}; s[2].positions_rad.resize(2); },
         "message 3 of 5 on /joint_states carries the joints [a, b]"},
        {"stamp goes back", [](auto& s) { s[4].stamp_ns = s[2].stamp_ns; },
         "message 5 of 5 on /joint_states: header stamp 1700000000040000123 ns is not after "
         "message 4's 1700000000060000123 ns"},
        {"positions do not match names", [](auto& s) { s[1].positions_rad.pop_back(); },
         "message 2 of 5 on /joint_states has 2 positions for 3 joint names"},
        {"non-finite position",
         [](auto& s) { s[2].positions_rad[1] = std::numeric_limits<double>::quiet_NaN(); },
         "message 3 of 5 on /joint_states: the position of joint 'b' is nan"},
        {"a name twice", [](auto& s) { for (auto& m : s) m.names = {"a", "b", "a"}; },
         "message 1 on /joint_states names joint 'a' twice"},
    };
    for (const Case& c : cases) {
        ScratchDir dir;
        auto states = arm_states(5);
        c.spoil(states);
        const std::string error = error_of(write_bag(dir, {{"/joint_states", states, {}}}));
        EXPECT_NE(error.find(c.words), std::string::npos) << c.name << ": " << error;
    }
}

TEST(RosbagLogReader, NotABagOrNoMessages) {
    ScratchDir dir;
    const auto broken = dir.write("broken.bag", "#ROSBAG V2.0\nthis is not a bag");
    const std::string error = error_of(broken);
    EXPECT_NE(error.find("cannot read it as a ROS 1 bag"), std::string::npos) << error;
    const std::string missing = error_of(dir / "absent.bag", {});
    EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
}

TEST(RosbagLogReader, CsvFilesAreStillReadAsCsv) {
    ScratchDir dir;
    const auto file = dir.write("log.csv", "t,q1\n0,0.5\n0.1,0.25\n");
    EXPECT_EQ(read_position_log(file).format, LogFormat::plain);
}

}  // namespace
}  // namespace estbench

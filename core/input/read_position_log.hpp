// Reads a joint-position log file into a PositionLog: the one entry point of this module.
#pragma once

#include "input/log_format.hpp"
#include "input/log_read_error.hpp"
#include "series/kinematic_series.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

struct LoadedLog {
    PositionLog log;
    LogFormat format = LogFormat::plain;  // the format that was read (never automatic)
    // rostopic logs: the first header stamp (ns since the epoch). Times in `log` are relative to
    // it, t = (stamp - time_origin_ns) / 1e9 s, which keeps sub-microsecond resolution that
    // absolute epoch seconds in a double would lose. 0 for plain logs (times as written).
    std::int64_t time_origin_ns = 0;
    std::string topic;  // rosbag logs: the topic read
};

// What to read from a ROS 1 bag (other formats take none of these).
struct LogReadOptions {
    std::string topic;                // the sensor_msgs/JointState topic; empty: the bag's one
    std::vector<std::string> joints;  // joints by name, in this order; empty: all, as message 1
    bool receipt_time = false;        // sample times from the bag's record times, not header stamps
};

// Reads `file` in `format` (automatic: a ROS 1 bag from its first bytes, else from the CSV
// header); `options` apply to bags only. Guarantees at least one sample, at
// least one joint, finite positions and strictly increasing times. Throws LogReadError, which
// names the file, line and column, on every malformed input; never crashes.
LoadedLog read_position_log(const std::filesystem::path& file,
                            LogFormat format = LogFormat::automatic,
                            const LogReadOptions& options = {});

}  // namespace estbench

// The joint-position log formats estbench reads, and how each is recognised from its header.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace estbench {

enum class LogFormat {
    automatic,  // decide from the header
    plain,      // t,q1,...,qN   (s, rad)
    rostopic,   // `rostopic echo -p /joint_states` (%time,field.header.seq,...; ns, rad)
    rosbag,     // a ROS 1 bag (sensor_msgs/JointState messages; ns, rad)
};

// "auto", "plain", "rostopic", "rosbag".
std::string_view log_format_name(LogFormat format);
std::optional<LogFormat> parse_log_format(std::string_view name);

// plain when the first column is "t", rostopic when it is "%time", nullopt otherwise.
std::optional<LogFormat> detect_log_format(const std::vector<std::string>& header);

// True when the file starts as every ROS 1 bag does ("#ROSBAG V2.0\n").
bool starts_like_rosbag(const std::filesystem::path& file);

// One line describing both headers, for error messages.
std::string expected_headers_text();

}  // namespace estbench

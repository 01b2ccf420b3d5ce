#include "input/log_format.hpp"

#include <algorithm>
#include <fstream>

namespace estbench {

std::string_view log_format_name(LogFormat format) {
    switch (format) {
        case LogFormat::automatic: return "auto";
        case LogFormat::plain: return "plain";
        case LogFormat::rostopic: return "rostopic";
        case LogFormat::rosbag: return "rosbag";
    }
    return "unknown";
}

std::optional<LogFormat> parse_log_format(std::string_view name) {
    for (LogFormat f : {LogFormat::automatic, LogFormat::plain, LogFormat::rostopic, LogFormat::rosbag})
        if (log_format_name(f) == name) return f;
    return std::nullopt;
}

std::optional<LogFormat> detect_log_format(const std::vector<std::string>& header) {
    if (header.empty()) return std::nullopt;
    if (header.front() == "t") return LogFormat::plain;
    if (header.front() == "%time") return LogFormat::rostopic;
    return std::nullopt;
}

bool starts_like_rosbag(const std::filesystem::path& file) {
    static constexpr char kMagic[] = "#ROSBAG V2.0\n";
    std::ifstream stream(file, std::ios::binary);
    char start[sizeof kMagic - 1] = {};
    return stream.read(start, sizeof start) && std::equal(start, start + sizeof start, kMagic);
}

std::string expected_headers_text() {
    return "expected a plain log header 't,q1,...,qN' (seconds, radians) or a "
           "`rostopic echo -p /joint_states` header '%time,field.header.seq,field.header.stamp,"
           "...,field.position0,...' (nanoseconds, radians), or a ROS 1 bag";
}

}  // namespace estbench

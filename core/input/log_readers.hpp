// The format readers behind read_position_log. The CSV ones read the rows after the header line.
#pragma once

#include "input/csv_rows.hpp"
#include "input/read_position_log.hpp"

#include <string>
#include <vector>

namespace estbench {

// Plain CSV: t,q1,...,qN (s, rad).
LoadedLog read_plain_log(CsvRows& rows, const std::vector<std::string>& header);

// `rostopic echo -p /joint_states`: header stamps (ns), field.positionK (rad), seq jumps as gaps.
LoadedLog read_rostopic_log(CsvRows& rows, const std::vector<std::string>& header);

// A ROS 1 bag's sensor_msgs/JointState messages (rosbag_log_reader.cpp).
LoadedLog read_rosbag_log(const std::filesystem::path& file, const LogReadOptions& options);

}  // namespace estbench

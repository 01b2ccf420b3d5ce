// The measured log CSV: what `estbench measure` writes and `estbench apply` reads (its plain
// format). One row per delivered sample; dropped samples are absent:
//   t,q1..qN                                                     (s, rad)
// Numbers are the shortest text that reads back as the same double.
#pragma once

#include "series/kinematic_series.hpp"

#include <filesystem>
#include <string>

namespace estbench {

// The header line, without the newline.
std::string position_log_csv_header(std::size_t joint_count);

// Writes `log` atomically. Throws ReportWriteError; std::invalid_argument if the position
// matrix does not match the time count.
void write_position_log_csv(const std::filesystem::path& file, const PositionLog& log);

}  // namespace estbench

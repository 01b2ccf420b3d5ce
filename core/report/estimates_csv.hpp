// The estimates CSV: what `estbench apply` writes. One row per sample:
//   t,q1..qN,qd1..qdN,qdd1..qddN                                (s, rad, rad/s, rad/s^2)
// followed by qd1_var..qdN_var,qdd1_var..qddN_var ((rad/s)^2, (rad/s^2)^2) when the estimator
// reports variances. Numbers are the shortest text that reads back as the same double.
#pragma once

#include "series/kinematic_series.hpp"

#include <filesystem>
#include <string>

namespace estbench {

// The header line, without the newline.
std::string estimates_csv_header(std::size_t joint_count, bool with_variances);

// Writes `estimates` to `file` atomically. Throws ReportWriteError; std::invalid_argument if
// the series' matrices do not match its time count.
void write_estimates_csv(const std::filesystem::path& file, const KinematicSeries& estimates);

// A kept-estimates file (estimates/<id>.csv of a run folder): the same rows, whole in memory
// (the keep window bounds them), followed by the end record (results/end_record.hpp).
void write_kept_estimates_csv(const std::filesystem::path& file, const KinematicSeries& estimates);

}  // namespace estbench

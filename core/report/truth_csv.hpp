// The truth CSV: what `estbench simulate` writes. One row per report time:
//   t,q1..qN,qd1..qdN,qdd1..qddN                                (s, rad, rad/s, rad/s^2)
// the simulated joint positions, velocities and realized accelerations. Deliberately the same
// schema as the estimates CSV (estimates_csv.hpp) without variances, so that truth and
// estimates are read, compared and plotted by the same code.
#pragma once

#include "series/kinematic_series.hpp"

#include <filesystem>

namespace estbench {

// Writes `truth` atomically. Throws ReportWriteError; std::invalid_argument if the series has
// variances (a truth has none) or its matrices do not match its time count.
void write_truth_csv(const std::filesystem::path& file, const KinematicSeries& truth);

}  // namespace estbench

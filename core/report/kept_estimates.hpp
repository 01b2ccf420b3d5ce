// Raw estimates and truth kept for plots (the matrix's `keep:` cells and window):
//   estimates/<run id>.csv   the estimates CSV (estimates_csv.hpp), rows inside the window
//   estimates/index.csv      estimator,params,scenario,rate_hz,sensor,seed,file
//   truth/<scenario>.csv     the truth inside the window, at most 1 kHz (t,q..,qd..,qdd..)
#pragma once

#include "series/kinematic_series.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

struct TimeWindow {
    double begin_s = 0.0;
    double end_s = 2.5;  // inclusive
};

// The samples of `series` with begin_s <= t <= end_s, every `stride`-th one (counted from the
// first sample of the series, so that the kept instants do not depend on the window).
KinematicSeries slice_window(const KinematicSeries& series, const TimeWindow& window,
                             std::size_t stride = 1);

struct KeptEstimatesEntry {
    std::string estimator, params, scenario;
    double rate_hz = 0.0;
    std::string sensor;
    std::uint64_t seed = 0;
    std::string file;  // relative to the estimates folder
};

// Throws ReportWriteError.
void write_estimates_index(const std::filesystem::path& file,
                           const std::vector<KeptEstimatesEntry>& entries);

}  // namespace estbench

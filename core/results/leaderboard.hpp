// The leaderboard: per scenario x rate x sensor, every estimator configuration's metrics
// averaged over seeds x joints (ok runs only), ranked by the mean velocity RMSE. Causal and
// non-causal estimators are ranked apart: a smoother that sees the future is not a rival of a
// filter that cannot.
#pragma once

#include "results/planned_run.hpp"
#include "results/run_row.hpp"
#include "results/statistics.hpp"

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace estbench {

struct LeaderboardEntry {
    std::string scenario;
    double rate_hz = 0.0;
    std::string sensor;
    bool causal = true;
    std::size_t rank = 0;  // 1 = best within (group, causal); 0 when no run of it scored
    std::string estimator;
    std::string params;
    std::size_t runs = 0;    // runs with a result (one per seed)
    std::size_t failed = 0;  // of those, runs whose status is not ok
    // Over seeds x joints of ok runs, one value per metric column (metric_columns() order).
    std::vector<MeanWithInterval> metrics;
    double ns_per_sample_median = 0.0;  // host-dependent: median over ok runs and joints
    double ns_p99_median = 0.0;         // host-dependent
    double ns_max_max = 0.0;            // host-dependent: the largest single update seen
    // The largest false motion of any seed x joint (rad/s; NaN: no rest in any run).
    double vel_rest_max_abs_max = std::numeric_limits<double>::quiet_NaN();
};

// Groups in the order they first appear in `plan`; within a group: causal first, then by rank;
// unranked configurations last, in plan order. Ties in velocity RMSE keep plan order.
// `rows` are the runs.csv rows of the runs that have results (any order).
std::vector<LeaderboardEntry> compute_leaderboard(const std::vector<PlannedRun>& plan,
                                                  const std::vector<RunRow>& rows);

}  // namespace estbench

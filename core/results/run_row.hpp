// One row of runs.csv: one joint of one run (estimator configuration x cell). The column
// table below is the single definition of the metric columns, shared by the writer
// (core/report/runs_csv) and the reader (run_folder_reader), so that they cannot drift.
#pragma once

#include "results/run_status.hpp"
#include "scoring/scores.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace estbench {

struct RunRow {
    std::string estimator;  // plugin id
    std::string params;     // "name=value;..." in the plugin's declared order
    std::string scenario;
    double rate_hz = 0.0;
    std::string sensor;
    std::uint64_t seed = 0;
    std::size_t joint = 1;  // 1-based
    RunStatus status = RunStatus::ok;
    std::string message;
    JointScore score = not_applicable_score();  // NaN where a metric does not apply
    // Host-dependent CPU cost of one update, per joint-sample (ns): median, 99th percentile, max.
    double ns_per_sample = std::numeric_limits<double>::quiet_NaN();
    double ns_p99 = std::numeric_limits<double>::quiet_NaN();
    double ns_max = std::numeric_limits<double>::quiet_NaN();

    static JointScore not_applicable_score() {
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        JointScore s;
        s.vel_rmse = s.acc_rmse = s.vel_nrmse = s.acc_nrmse = nan;
        s.vel_max_abs = s.acc_max_abs = s.vel_delay_s = s.acc_delay_s = nan;
        s.vel_jitter = s.acc_jitter = s.vel_within_3sigma = s.acc_within_3sigma = nan;
        s.vel_nees = s.acc_nees = nan;
        s.vel_rest_rmse = s.vel_rest_max_abs = nan;
        return s;
    }
};

// A metric column of runs.csv: its name, where the value lives, and whether it depends on
// the host (timing) rather than only on the inputs and seeds.
struct MetricColumn {
    const char* name;
    double (*get)(const RunRow&);
    void (*set)(RunRow&, double);
    bool host_dependent;
};

#define ESTBENCH_SCORE_COLUMN(field) \
    MetricColumn { #field, [](const RunRow& r) { return r.score.field; }, \
                   [](RunRow& r, double v) { r.score.field = v; }, false }
#define ESTBENCH_TIMING_COLUMN(field) \
    MetricColumn { #field, [](const RunRow& r) { return r.field; }, \
                   [](RunRow& r, double v) { r.field = v; }, true }

// In runs.csv order (see docs/running-a-matrix.md, "The run folder schema").
inline const std::array<MetricColumn, 19>& metric_columns() {
    static const std::array<MetricColumn, 19> columns{
        ESTBENCH_SCORE_COLUMN(vel_rmse),          ESTBENCH_SCORE_COLUMN(acc_rmse),
        ESTBENCH_SCORE_COLUMN(vel_nrmse),         ESTBENCH_SCORE_COLUMN(acc_nrmse),
        ESTBENCH_SCORE_COLUMN(vel_max_abs),       ESTBENCH_SCORE_COLUMN(acc_max_abs),
        ESTBENCH_SCORE_COLUMN(vel_delay_s),       ESTBENCH_SCORE_COLUMN(acc_delay_s),
        ESTBENCH_SCORE_COLUMN(vel_jitter),        ESTBENCH_SCORE_COLUMN(acc_jitter),
        ESTBENCH_SCORE_COLUMN(vel_within_3sigma), ESTBENCH_SCORE_COLUMN(acc_within_3sigma),
        ESTBENCH_TIMING_COLUMN(ns_per_sample),    ESTBENCH_TIMING_COLUMN(ns_p99),
        ESTBENCH_TIMING_COLUMN(ns_max),           ESTBENCH_SCORE_COLUMN(vel_nees),
        ESTBENCH_SCORE_COLUMN(acc_nees),          ESTBENCH_SCORE_COLUMN(vel_rest_rmse),
        ESTBENCH_SCORE_COLUMN(vel_rest_max_abs)};
    return columns;
}

#undef ESTBENCH_SCORE_COLUMN
#undef ESTBENCH_TIMING_COLUMN

// The identifying columns, before the metric columns.
inline constexpr std::array<const char*, 9> kRunIdentityColumns{
    "estimator", "params", "scenario", "rate_hz", "sensor", "seed", "joint", "status", "message"};

}  // namespace estbench

// Scoring an estimator's output against the simulator's truth. See docs/metrics.md.
#pragma once

#include "scoring/rest_periods.hpp"
#include "series/kinematic_series.hpp"

#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace estbench {

struct ScoringOptions {
    std::size_t warmup_samples = 0;  // the estimator's declared warm-up (leading estimates skipped)
    double warmup_s = 0.0;           // and estimates before this time are skipped too
    double delay_search_min_s = -0.05;  // delay search range for tau*
    double delay_search_max_s = 0.5;
    RestSettings rest;               // what counts as the truth at rest (still-period metric)
};

// Metrics of one joint. NaN where a metric does not apply (e.g. 3-sigma without variances).
struct JointScore {
    double vel_rmse = 0, acc_rmse = 0;        // rad/s, rad/s^2
    double vel_nrmse = 0, acc_nrmse = 0;      // RMSE / RMS(truth)
    double vel_max_abs = 0, acc_max_abs = 0;  // max |error|
    double vel_delay_s = 0, acc_delay_s = 0;  // tau* minimizing RMSE(xhat(t), x(t - tau))
    double vel_jitter = 0, acc_jitter = 0;    // RMSE after shifting by tau*
    double vel_within_3sigma = 0, acc_within_3sigma = 0;  // share of |error| <= 3 sigma
    double vel_nees = 0, acc_nees = 0;        // mean normalized error squared
    // Still periods (rest_periods.hpp): velocity RMSE over the scored estimates while the
    // joint's truth is at rest, and the largest |velocity estimate| there. NaN without rest.
    double vel_rest_rmse = std::numeric_limits<double>::quiet_NaN();
    double vel_rest_max_abs = std::numeric_limits<double>::quiet_NaN();
};

// Thrown for estimates that cannot be scored against this truth (joint counts differ, times
// out of order or outside the truth, a bad search range); what() says which and why.
class ScoringError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One score per joint. The truth is dense (its report times cover every estimate's time);
// it is interpolated at each estimate's time and at shifted times.
// Estimate times must be strictly increasing and within the truth's report times. Acceleration
// metrics are NaN when the estimates carry no accelerations; consistency metrics are NaN
// without variances; delay and jitter are NaN when no scored estimate has a shifted time inside
// the truth for the whole search range. Throws ScoringError.
std::vector<JointScore> score_estimates(const KinematicSeries& truth,
                                        const KinematicSeries& estimates,
                                        const ScoringOptions& options);

class ScoringTruth;
// The same with the truth already prepared (scoring_truth.hpp): a matrix cell's runs share one,
// built once per cell instead of once per run (its checks read every report time). Same scores.
std::vector<JointScore> score_estimates(const ScoringTruth& truth,
                                        const KinematicSeries& estimates,
                                        const ScoringOptions& options);

}  // namespace estbench

// Per-joint scores of an estimator's output against the truth. Definitions: docs/metrics.md.
#include "scoring/scores.hpp"

#include "scoring/delay_search.hpp"
#include "scoring/scoring_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace estbench {

namespace {

constexpr double not_applicable = std::numeric_limits<double>::quiet_NaN();

std::string seconds_text(double t_s) {
    char text[64];
    std::snprintf(text, sizeof text, "%.10g s", t_s);
    return text;
}

bool sized(const JointMatrix& m, std::size_t samples, std::size_t joints) {
    return m.joint_count == joints && m.data.size() == samples * joints;
}

void check_estimates(const KinematicSeries& estimates, std::size_t joints) {
    const std::size_t n = estimates.sample_count();
    if (estimates.velocity_rad_s.joint_count != joints)
        throw ScoringError("the estimates have " +
                           std::to_string(estimates.velocity_rad_s.joint_count) +
                           " joints; the truth has " + std::to_string(joints));
    if (!sized(estimates.velocity_rad_s, n, joints))
        throw ScoringError("the estimates have " +
                           std::to_string(estimates.velocity_rad_s.data.size()) +
                           " velocity values for " + std::to_string(n) + " times x " +
                           std::to_string(joints) + " joints");
    const auto optional_sized = [&](const JointMatrix& m, const char* what) {
        if (!m.data.empty() && !sized(m, n, joints))
            throw ScoringError(std::string("the estimates have ") + std::to_string(m.data.size()) +
                               " " + what + " values for " + std::to_string(n) + " times x " +
                               std::to_string(joints) + " joints");
    };
    optional_sized(estimates.acceleration_rad_s2, "acceleration");
    optional_sized(estimates.velocity_variance, "velocity variance");
    optional_sized(estimates.acceleration_variance, "acceleration variance");
    for (std::size_t k = 1; k < n; ++k)
        if (!(estimates.time_s[k] > estimates.time_s[k - 1]))
            throw ScoringError("the estimate times are not strictly increasing at estimate " +
                               std::to_string(k) + " (" + seconds_text(estimates.time_s[k]) +
                               " after " + seconds_text(estimates.time_s[k - 1]) + ")");
}

// Running sums of one quantity of one joint over the scored estimates (no shift).
struct ErrorSums {
    double squared = 0.0;
    double truth_squared = 0.0;
    double max_abs = 0.0;
    std::size_t within_3sigma = 0;
    double normalized_squared = 0.0;
    bool nan_seen = false;

    void add(double error, double truth) {
        squared += error * error;
        truth_squared += truth * truth;
        if (std::isnan(error)) nan_seen = true;
        max_abs = std::max(max_abs, std::abs(error));
    }
    void add_variance(double error, double variance) {
        if (std::isnan(error) || std::isnan(variance)) {
            normalized_squared += not_applicable;
            return;
        }
        // A zero or negative variance claims certainty: only an exact estimate is consistent.
        if (variance > 0.0) {
            within_3sigma += error * error <= 9.0 * variance ? 1 : 0;
            normalized_squared += error * error / variance;
        } else if (error == 0.0) {
            ++within_3sigma;
        } else {
            normalized_squared += std::numeric_limits<double>::infinity();
        }
    }
};

struct QuantityScore {
    double rmse = not_applicable, nrmse = not_applicable, max_abs = not_applicable;
    double within_3sigma = not_applicable, nees = not_applicable;
};

QuantityScore finish(const ErrorSums& sums, std::size_t count, bool with_variance) {
    QuantityScore score;
    if (count == 0) return score;
    const double n = static_cast<double>(count);
    score.rmse = std::sqrt(sums.squared / n);
    const double truth_rms = std::sqrt(sums.truth_squared / n);
    score.nrmse = truth_rms > 0.0 ? score.rmse / truth_rms : not_applicable;
    score.max_abs = sums.nan_seen ? not_applicable : sums.max_abs;
    if (with_variance) {
        score.within_3sigma = static_cast<double>(sums.within_3sigma) / n;
        score.nees = sums.normalized_squared / n;
    }
    return score;
}

// Whether every instant is a report time of a uniform truth (within 1e-6 report steps).
bool on_report_grid(const TruthInterpolator& truth, const double* times_s, std::size_t count) {
    if (!truth.uniform()) return false;
    const double h = truth.report_step_s();
    const auto last = static_cast<std::int64_t>(truth.report_count()) - 1;
    for (std::size_t k = 0; k < count; ++k) {
        const std::int64_t i = std::llround((times_s[k] - truth.start_s()) / h);
        if (i < 0 || i > last ||
            std::abs(times_s[k] - truth.report_time_s(static_cast<std::size_t>(i))) > 1e-6 * h)
            return false;
    }
    return true;
}

}  // namespace

std::vector<JointScore> score_estimates(const KinematicSeries& truth,
                                        const KinematicSeries& estimates,
                                        const ScoringOptions& options) {
    return score_estimates(ScoringTruth(truth, options.rest), estimates, options);
}

std::vector<JointScore> score_estimates(const ScoringTruth& prepared,
                                        const KinematicSeries& estimates,
                                        const ScoringOptions& options) {
    const KinematicSeries& truth = prepared.series();
    const TruthInterpolator& dense = prepared.interpolator();
    const std::size_t joints = dense.joint_count();
    check_estimates(estimates, joints);
    if (!(std::isfinite(options.warmup_s)))
        throw ScoringError("warm-up time " + seconds_text(options.warmup_s) +
                           ": expected a finite time");
    if (!(std::isfinite(options.delay_search_min_s) && std::isfinite(options.delay_search_max_s) &&
          options.delay_search_min_s <= options.delay_search_max_s))
        throw ScoringError("delay search range [" + seconds_text(options.delay_search_min_s) +
                           ", " + seconds_text(options.delay_search_max_s) +
                           "]: expected finite bounds with min <= max");

    const std::vector<double>& times = estimates.time_s;
    const std::size_t n = times.size();
    const double tolerance_s = 1e-6 * dense.report_step_s();
    if (n > 0 && (times.front() < dense.start_s() - tolerance_s ||
                  times.back() > dense.end_s() + tolerance_s))
        throw ScoringError("the estimates span [" + seconds_text(times.front()) + ", " +
                           seconds_text(times.back()) + "], outside the truth's [" +
                           seconds_text(dense.start_s()) + ", " + seconds_text(dense.end_s()) +
                           "]");

    // Scored estimates: after the declared warm-up samples and not before warmup_s.
    std::size_t first = std::min<std::size_t>(options.warmup_samples, n);
    while (first < n && times[first] < options.warmup_s) ++first;
    const std::size_t count = n - first;
    const double* scored_times = times.data() + first;
    const bool on_grid = on_report_grid(dense, scored_times, count);

    const bool with_acceleration = !estimates.acceleration_rad_s2.data.empty();
    const bool with_variance = estimates.has_variances();
    const bool with_acceleration_variance =
        with_acceleration && !estimates.acceleration_variance.data.empty();

    // Unshifted errors: the truth at each estimate's own time.
    std::vector<ErrorSums> velocity(joints), acceleration(joints);
    std::vector<StillPeriodScore> still;
    for (std::size_t j = 0; j < joints; ++j) still.emplace_back(prepared.rest_intervals(j, options.rest));
    std::vector<double> q(joints), qd(joints), qdd(joints);
    // Estimates more than a few reports apart read their truth rows a page or more apart,
    // which the hardware does not foresee: fetched kTruthLead estimates ahead.
    constexpr std::size_t kTruthLead = 8;
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t row = first + k;
        const double* truth_velocity;
        const double* truth_acceleration;
        if (on_grid) {
            if (k + kTruthLead < count) {
                const std::size_t ahead = dense.grid_report(scored_times[k + kTruthLead]);
                for (const JointMatrix* m : {&truth.velocity_rad_s, &truth.acceleration_rad_s2}) {
                    const char* row = reinterpret_cast<const char*>(m->row_data(ahead));
                    __builtin_prefetch(row);  // and the row's end, often on the next line
                    __builtin_prefetch(row + joints * sizeof(double) - 1);
                }
            }
            const std::size_t report = dense.grid_report(scored_times[k]);
            truth_velocity = truth.velocity_rad_s.row_data(report);
            truth_acceleration = truth.acceleration_rad_s2.row_data(report);
        } else {
            dense.sample(scored_times[k], q.data(), qd.data(), qdd.data());
            truth_velocity = qd.data();
            truth_acceleration = qdd.data();
        }
        for (std::size_t j = 0; j < joints; ++j) {
            const double v_error = estimates.velocity_rad_s.at(row, j) - truth_velocity[j];
            velocity[j].add(v_error, truth_velocity[j]);
            still[j].add(scored_times[k], estimates.velocity_rad_s.at(row, j), truth_velocity[j]);
            if (with_variance)
                velocity[j].add_variance(v_error, estimates.velocity_variance.at(row, j));
            if (with_acceleration) {
                const double a_error =
                    estimates.acceleration_rad_s2.at(row, j) - truth_acceleration[j];
                acceleration[j].add(a_error, truth_acceleration[j]);
                if (with_acceleration_variance)
                    acceleration[j].add_variance(a_error,
                                                 estimates.acceleration_variance.at(row, j));
            }
        }
    }

    // Delay and jitter: over the scored estimates whose shifted times t - tau stay within the
    // truth for every tau in the search range, so that every tau is judged on the same samples.
    std::size_t delay_first = 0;
    while (delay_first < count &&
           scored_times[delay_first] - options.delay_search_max_s < dense.start_s() - tolerance_s)
        ++delay_first;
    std::size_t delay_end = count;
    while (delay_end > delay_first &&
           scored_times[delay_end - 1] - options.delay_search_min_s > dense.end_s() + tolerance_s)
        --delay_end;
    const EstimateInstants instants{scored_times + delay_first, delay_end - delay_first, 1,
                                    on_grid};
    std::vector<DelaySeries> series;
    for (std::size_t j = 0; j < joints && instants.count > 0; ++j)
        series.push_back(
            {{estimates.velocity_rad_s.data.data() + (first + delay_first) * joints + j, joints},
             j,
             1});
    if (with_acceleration)
        for (std::size_t j = 0; j < joints && instants.count > 0; ++j)
            series.push_back(
                {{estimates.acceleration_rad_s2.data.data() + (first + delay_first) * joints + j,
                  joints},
                 j,
                 2});
    DelaySearchOptions search;
    search.min_s = options.delay_search_min_s;
    search.max_s = options.delay_search_max_s;
    const std::vector<DelayEstimate> delays = instants.count > 0
                                                  ? find_delays(prepared, instants, series, search)
                                                  : std::vector<DelayEstimate>(2 * joints);

    std::vector<JointScore> scores(joints);
    for (std::size_t j = 0; j < joints; ++j) {
        JointScore& score = scores[j];
        const QuantityScore v = finish(velocity[j], count, with_variance);
        score.vel_rmse = v.rmse;
        score.vel_nrmse = v.nrmse;
        score.vel_max_abs = v.max_abs;
        score.vel_within_3sigma = v.within_3sigma;
        score.vel_nees = v.nees;
        score.vel_delay_s = delays[j].delay_s;
        score.vel_jitter = delays[j].jitter;
        score.vel_rest_rmse = still[j].velocity_rmse();
        score.vel_rest_max_abs = still[j].largest_false_motion();
        const QuantityScore a = with_acceleration
                                    ? finish(acceleration[j], count, with_acceleration_variance)
                                    : QuantityScore{};
        score.acc_rmse = a.rmse;
        score.acc_nrmse = a.nrmse;
        score.acc_max_abs = a.max_abs;
        score.acc_within_3sigma = a.within_3sigma;
        score.acc_nees = a.nees;
        score.acc_delay_s = with_acceleration ? delays[joints + j].delay_s : not_applicable;
        score.acc_jitter = with_acceleration ? delays[joints + j].jitter : not_applicable;
    }
    return scores;
}

}  // namespace estbench

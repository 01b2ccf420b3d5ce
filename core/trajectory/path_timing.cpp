#include "trajectory/path_timing.hpp"

#include "trajectory/trajectory_error.hpp"
#include "trajectory/trajectory_scan.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

namespace {

constexpr double kScanRateHz = 1000.0;   // the final check
constexpr double kSearchRateHz = 250.0;  // the search: 4x cheaper, then checked at kScanRateHz
constexpr int kRampCandidates = 8;  // ramps T/2 * i / 8, i = 1..8

PathTiming measured(const std::vector<std::vector<double>>& knots, double duration_s, double ramp_s,
                    double rate_hz) {
    PathTiming timing;
    timing.trajectory = std::make_shared<JointPathTrajectory>(knots, SmoothTimeLaw(duration_s, ramp_s));
    for (const JointExtremes& e : scan_trajectory(*timing.trajectory, rate_hz))
        timing.peaks.push_back({e.peak_speed_rad_s, e.peak_acceleration_rad_s2});
    return timing;
}

// max over joints of peak / allowed, speed against fraction * limit.
double worst_ratio(const PathTiming& timing, const PathLimits& limits, double fraction) {
    double worst = 0.0;
    for (std::size_t j = 0; j < timing.peaks.size(); ++j) {
        worst = std::max(worst, timing.peaks[j].peak_speed_rad_s / (fraction * limits.speed_limit_rad_s[j]));
        if (limits.acceleration_limit_rad_s2 > 0.0)
            worst = std::max(worst, timing.peaks[j].peak_acceleration_rad_s2 / limits.acceleration_limit_rad_s2);
    }
    return worst;
}

PathTiming best_ramp(const std::vector<std::vector<double>>& knots, double duration_s, const PathLimits& limits,
                     double fraction, double rate_hz = kScanRateHz) {
    PathTiming best;
    double best_ratio = INFINITY;
    for (int i = 1; i <= kRampCandidates; ++i) {
        PathTiming candidate = measured(knots, duration_s, 0.5 * duration_s * i / kRampCandidates, rate_hz);
        const double ratio = worst_ratio(candidate, limits, fraction);
        if (ratio < best_ratio) {
            best_ratio = ratio;
            best = std::move(candidate);
        }
    }
    return best;
}

void check_limits(const std::vector<std::vector<double>>& knots, const PathLimits& limits) {
    if (knots.empty() || limits.speed_limit_rad_s.size() != knots.front().size())
        throw TrajectoryError("path timing: one speed limit per joint expected");
    for (double v : limits.speed_limit_rad_s)
        if (!(v > 0.0)) throw TrajectoryError("path timing: every joint needs a positive speed limit");
    if (!(limits.speed_limit_fraction > 0.0 && limits.speed_limit_fraction <= 1.0))
        throw TrajectoryError("path timing: speed-limit fraction must be in (0, 1]");
    if (!(limits.rounding_s > 0.0)) throw TrajectoryError("path timing: rounding must be > 0");
}

}  // namespace

bool path_within_limits(const PathTiming& timing, const PathLimits& limits, double speed_limit_fraction) {
    return worst_ratio(timing, limits, speed_limit_fraction) <= 1.0 + 1e-9;
}

PathTiming path_timing_for_duration(const std::vector<std::vector<double>>& knots_q_rad, double duration_s,
                                    const PathLimits& limits) {
    check_limits(knots_q_rad, limits);
    return best_ramp(knots_q_rad, duration_s, limits, 1.0);
}

PathTiming shortest_path_timing(const std::vector<std::vector<double>>& knots_q_rad, const PathLimits& limits) {
    check_limits(knots_q_rad, limits);
    const double fraction = limits.speed_limit_fraction;
    const auto fits = [&](double duration_s) {
        return worst_ratio(best_ramp(knots_q_rad, duration_s, limits, fraction, kSearchRateHz), limits, fraction) <= 1.0;
    };
    // Grow until feasible, then bisect on the rounding grid.
    double high = limits.rounding_s;
    while (!fits(high)) {
        high *= 2.0;
        if (high > 1000.0) throw TrajectoryError("path timing: no duration up to 1000 s keeps the joints within their limits");
    }
    long low_steps = std::max(0L, static_cast<long>(std::floor(high / 2.0 / limits.rounding_s)));
    long high_steps = static_cast<long>(std::ceil(high / limits.rounding_s));
    while (high_steps - low_steps > 1) {
        const long middle = (low_steps + high_steps) / 2;
        if (fits(middle * limits.rounding_s)) high_steps = middle;
        else low_steps = middle;
    }
    // The coarse search may miss a peak between its samples: step up until the fine scan agrees.
    for (long steps = high_steps;; ++steps) {
        PathTiming timing = best_ramp(knots_q_rad, steps * limits.rounding_s, limits, fraction);
        if (worst_ratio(timing, limits, fraction) <= 1.0 || steps > 2 * high_steps) return timing;
    }
}

}  // namespace estbench

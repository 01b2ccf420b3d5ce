#include "scoring/rest_periods.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

std::vector<RestInterval> rest_intervals(const KinematicSeries& truth, std::size_t joint,
                                         const RestSettings& settings) {
    std::vector<RestInterval> intervals;
    const std::size_t n = truth.sample_count();
    std::size_t k = 0;
    while (k < n) {
        if (!(std::abs(truth.velocity_rad_s.at(k, joint)) <= settings.speed_bound_rad_s)) {
            ++k;
            continue;
        }
        const std::size_t first = k;
        while (k + 1 < n && std::abs(truth.velocity_rad_s.at(k + 1, joint)) <= settings.speed_bound_rad_s) ++k;
        const RestInterval interval{truth.time_s[first], truth.time_s[k]};
        if (interval.end_s - interval.begin_s >= settings.min_duration_s) intervals.push_back(interval);
        ++k;
    }
    return intervals;
}

void StillPeriodScore::add(double time_s, double velocity_estimate_rad_s, double velocity_truth_rad_s) {
    while (next_ < intervals_.size() && intervals_[next_].end_s < time_s) ++next_;
    if (next_ == intervals_.size() || time_s < intervals_[next_].begin_s) return;
    const double error = velocity_estimate_rad_s - velocity_truth_rad_s;
    squared_ += error * error;
    max_abs_estimate_ = std::max(max_abs_estimate_, std::abs(velocity_estimate_rad_s));
    ++count_;
}

double StillPeriodScore::velocity_rmse() const {
    return count_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                       : std::sqrt(squared_ / static_cast<double>(count_));
}

double StillPeriodScore::largest_false_motion() const {
    return count_ == 0 ? std::numeric_limits<double>::quiet_NaN() : max_abs_estimate_;
}

}  // namespace estbench

// The still-period metric: how an estimator behaves while the truth is at rest, the case a
// controller cares most about (a velocity estimate that is not zero there moves the arm).
// Definitions: docs/metrics.md, "Still periods".
#pragma once

#include "series/kinematic_series.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace estbench {

// A joint is at rest on an interval of at least min_duration_s over which its true speed
// |qd(t)| stays at or below speed_bound_rad_s at every truth report.
struct RestSettings {
    double speed_bound_rad_s = 1e-3;  // 0.057 deg/s: well below any commanded motion
    double min_duration_s = 0.2;      // shorter pauses (a sinusoid's turning point) are motion
    bool operator==(const RestSettings&) const = default;
};

struct RestInterval {
    double begin_s = 0.0;  // first report at rest
    double end_s = 0.0;    // last report at rest
};

// The rest intervals of one joint of a truth series, in time order.
std::vector<RestInterval> rest_intervals(const KinematicSeries& truth, std::size_t joint,
                                         const RestSettings& settings);

// Accumulates one joint's estimates that fall in its rest intervals. Estimates must come in
// increasing time order.
class StillPeriodScore {
public:
    explicit StillPeriodScore(std::vector<RestInterval> intervals) : intervals_(std::move(intervals)) {}

    void add(double time_s, double velocity_estimate_rad_s, double velocity_truth_rad_s);

    std::size_t count() const { return count_; }
    // RMSE of the velocity estimate over the estimates at rest (rad/s); NaN when none is.
    double velocity_rmse() const;
    // The largest false motion: max |velocity estimate| at rest (rad/s); NaN when none is.
    double largest_false_motion() const;

private:
    std::vector<RestInterval> intervals_;
    std::size_t next_ = 0;  // the first interval not yet passed
    std::size_t count_ = 0;
    double squared_ = 0.0;
    double max_abs_estimate_ = 0.0;
};

}  // namespace estbench

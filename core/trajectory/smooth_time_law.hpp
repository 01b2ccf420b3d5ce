// How a path's parameter u advances in time: from rest to a constant rate and back to rest,
// without a jerk step. The rate is U r(t) with r rising from 0 to 1 over ramp_s as the
// minimum-jerk polynomial (and falling back over the last ramp_s), so u' and u'' are
// continuous and zero at both ends. A ramp covers U ramp_s / 2 of u, hence
//   U = 1 / (duration_s - ramp_s),
// and with ramp_s = duration_s / 2 there is no constant-rate part.
#pragma once

#include "trajectory/minimum_jerk.hpp"

namespace estbench {

class SmoothTimeLaw {
public:
    // Throws TrajectoryError unless duration_s > 0 and 0 < ramp_s <= duration_s / 2.
    SmoothTimeLaw(double duration_s, double ramp_s);

    double duration_s() const { return duration_s_; }
    double ramp_s() const { return ramp_s_; }
    double cruise_rate_per_s() const { return rate_; }  // U
    // u, u' (1/s) and u'' (1/s^2) at t_s (clamped to [0, duration_s]).
    ScalarMotion evaluate(double t_s) const;

private:
    double duration_s_;
    double ramp_s_;
    double rate_;
};

}  // namespace estbench

#include "trajectory/smooth_time_law.hpp"

#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

namespace {

// The integral of the minimum-jerk profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 over
// [0, tau]: 5/2 tau^4 - 3 tau^5 + tau^6 (1/2 at tau = 1).
double minimum_jerk_integral(double tau) {
    const double t4 = tau * tau * tau * tau;
    return t4 * (2.5 - 3.0 * tau + tau * tau);
}

}  // namespace

SmoothTimeLaw::SmoothTimeLaw(double duration_s, double ramp_s) : duration_s_(duration_s), ramp_s_(ramp_s) {
    if (!(duration_s > 0.0) || !std::isfinite(duration_s)) throw TrajectoryError("time law: duration must be > 0");
    if (!(ramp_s > 0.0) || ramp_s > 0.5 * duration_s * (1.0 + 1e-12))
        throw TrajectoryError("time law: ramp must be in (0, duration / 2]");
    ramp_s_ = std::min(ramp_s, 0.5 * duration_s);
    rate_ = 1.0 / (duration_s_ - ramp_s_);
}

ScalarMotion SmoothTimeLaw::evaluate(double t_s) const {
    const double t = std::clamp(t_s, 0.0, duration_s_);
    ScalarMotion m;
    if (t < ramp_s_) {  // rising: u' = U s(t / ramp)
        const double tau = t / ramp_s_;
        const ScalarMotion s = minimum_jerk_unit(tau);
        m.position = rate_ * ramp_s_ * minimum_jerk_integral(tau);
        m.velocity = rate_ * s.position;
        m.acceleration = rate_ * s.velocity / ramp_s_;
    } else if (t > duration_s_ - ramp_s_) {  // falling: mirror image of the rise
        const double tau = (duration_s_ - t) / ramp_s_;
        const ScalarMotion s = minimum_jerk_unit(tau);
        m.position = 1.0 - rate_ * ramp_s_ * minimum_jerk_integral(tau);
        m.velocity = rate_ * s.position;
        m.acceleration = -rate_ * s.velocity / ramp_s_;
    } else {
        m.position = rate_ * (0.5 * ramp_s_ + (t - ramp_s_));
        m.velocity = rate_;
        m.acceleration = 0.0;
    }
    return m;
}

}  // namespace estbench

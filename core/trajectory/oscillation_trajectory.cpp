#include "trajectory/oscillation_trajectory.hpp"

#include "trajectory/minimum_jerk.hpp"
#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace estbench {

OscillationTrajectory::OscillationTrajectory(std::vector<JointOscillation> joints, double duration_s,
                                             double ramp_in_s, double ramp_out_s)
    : joints_(std::move(joints)), duration_s_(duration_s), ramp_in_s_(ramp_in_s),
      ramp_out_s_(ramp_out_s) {
    if (joints_.empty()) throw TrajectoryError("oscillation trajectory: no joints");
    if (!(duration_s_ > 0.0) || !std::isfinite(duration_s_))
        throw TrajectoryError("oscillation trajectory: duration must be positive and finite");
    if (!(ramp_in_s_ >= 0.0) || !(ramp_out_s_ >= 0.0))
        throw TrajectoryError("oscillation trajectory: ramps must be >= 0 s");
    if (ramp_in_s_ + ramp_out_s_ > duration_s_)
        throw TrajectoryError("oscillation trajectory: ramp-in plus ramp-out exceed the duration");
}

ScalarMotion OscillationTrajectory::envelope(double t_s) const {
    ScalarMotion r{1.0, 0.0, 0.0};
    if (ramp_in_s_ > 0.0 && t_s < ramp_in_s_) {
        const ScalarMotion u = minimum_jerk_unit(t_s / ramp_in_s_);
        r = {u.position, u.velocity / ramp_in_s_, u.acceleration / (ramp_in_s_ * ramp_in_s_)};
    } else if (ramp_out_s_ > 0.0 && t_s > duration_s_ - ramp_out_s_) {
        const ScalarMotion u = minimum_jerk_unit((duration_s_ - t_s) / ramp_out_s_);
        r = {u.position, -u.velocity / ramp_out_s_, u.acceleration / (ramp_out_s_ * ramp_out_s_)};
    }
    return r;
}

void OscillationTrajectory::evaluate(double t_s, double* q_rad, double* qd_rad_s,
                                     double* qdd_rad_s2) const {
    // Before the start and after the end the arm holds its position at rest.
    const bool holding = t_s < 0.0 || t_s >= duration_s_;
    const double t = std::clamp(t_s, 0.0, duration_s_);
    const ScalarMotion r = envelope(t);
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        const JointOscillation& joint = joints_[j];
        const ScalarMotion phi = joint.phase.evaluate(t);
        const double s = joint.amplitude_rad * std::sin(phi.position);
        const double c = joint.amplitude_rad * std::cos(phi.position);
        const double sd = c * phi.velocity;
        const double sdd = c * phi.acceleration - s * phi.velocity * phi.velocity;
        q_rad[j] = joint.offset_rad + r.position * s;
        if (holding) {
            qd_rad_s[j] = 0.0;
            qdd_rad_s2[j] = 0.0;
        } else {
            qd_rad_s[j] = r.velocity * s + r.position * sd;
            qdd_rad_s2[j] = r.acceleration * s + 2.0 * r.velocity * sd + r.position * sdd;
        }
    }
}

}  // namespace estbench

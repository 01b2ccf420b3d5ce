#include "trajectory/joint_path_trajectory.hpp"

#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace estbench {

JointPathTrajectory::JointPathTrajectory(const std::vector<std::vector<double>>& knots_q_rad, SmoothTimeLaw law)
    : law_(law) {
    if (knots_q_rad.size() < 4) throw TrajectoryError("joint path: needs at least 4 knots");
    const std::size_t joints = knots_q_rad.front().size();
    if (joints == 0) throw TrajectoryError("joint path: no joints");
    const double step = 1.0 / static_cast<double>(knots_q_rad.size() - 1);
    for (std::size_t j = 0; j < joints; ++j) {
        std::vector<double> values;
        for (std::size_t k = 0; k < knots_q_rad.size(); ++k) {
            if (knots_q_rad[k].size() != joints)
                throw TrajectoryError("joint path: knot " + std::to_string(k) + " has " +
                                      std::to_string(knots_q_rad[k].size()) + " joints, not " +
                                      std::to_string(joints));
            values.push_back(knots_q_rad[k][j]);
        }
        splines_.emplace_back(values.data(), values.size(), 0.0, step);
    }
    // Four samples per knot interval find the extremes of the cubic pieces closely enough for
    // timing; the timing is checked afterwards on the finished trajectory anyway.
    const std::size_t samples = 4 * (knots_q_rad.size() - 1);
    max_slope_.assign(joints, 0.0);
    max_curvature_.assign(joints, 0.0);
    for (std::size_t j = 0; j < joints; ++j)
        for (std::size_t i = 0; i <= samples; ++i) {
            const double u = static_cast<double>(i) / samples;
            max_slope_[j] = std::max(max_slope_[j], std::abs(splines_[j].prime(u)));
            max_curvature_[j] = std::max(max_curvature_[j], std::abs(splines_[j].double_prime(u)));
        }
}

void JointPathTrajectory::evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const {
    const ScalarMotion u = law_.evaluate(t_s);
    const double at = std::clamp(u.position, 0.0, 1.0);
    for (std::size_t j = 0; j < splines_.size(); ++j) {
        const double slope = splines_[j].prime(at);
        q_rad[j] = splines_[j](at);
        qd_rad_s[j] = slope * u.velocity;
        qdd_rad_s2[j] = splines_[j].double_prime(at) * u.velocity * u.velocity + slope * u.acceleration;
    }
}

}  // namespace estbench

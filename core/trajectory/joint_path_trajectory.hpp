// The joints following a Cartesian path without stopping: joint configurations q_k solved by
// inverse kinematics at evenly spaced knots u_k = k / (K - 1) of the path parameter, joined
// per joint by a cubic B-spline q(u) (Boost.Math cardinal_cubic_b_spline, twice continuously
// differentiable), traversed with a SmoothTimeLaw u(t). By the chain rule
//   qd  = q'(u) u'
//   qdd = q''(u) u'^2 + q'(u) u''
// so the arm starts and ends at rest and never stops in between.
#pragma once

#include "trajectory/reference_trajectory.hpp"
#include "trajectory/smooth_time_law.hpp"

#include <boost/math/interpolators/cardinal_cubic_b_spline.hpp>

#include <cstddef>
#include <vector>

namespace estbench {

class JointPathTrajectory final : public ReferenceTrajectory {
public:
    // knots_q_rad[k][j]: joint j at knot k (at least 4 knots, all with the same joint count).
    // Throws TrajectoryError otherwise.
    JointPathTrajectory(const std::vector<std::vector<double>>& knots_q_rad, SmoothTimeLaw law);

    std::size_t joint_count() const override { return splines_.size(); }
    double duration_s() const override { return law_.duration_s(); }
    void evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const override;

    const SmoothTimeLaw& time_law() const { return law_; }
    // Largest |dq/du| and |d2q/du2| of joint j over the path (sampled densely): what the
    // timing needs, since |qd| <= max|q'| U and the cruise |qdd| <= max|q''| U^2.
    double max_slope(std::size_t j) const { return max_slope_[j]; }
    double max_curvature(std::size_t j) const { return max_curvature_[j]; }

private:
    std::vector<boost::math::interpolators::cardinal_cubic_b_spline<double>> splines_;
    SmoothTimeLaw law_;
    std::vector<double> max_slope_;
    std::vector<double> max_curvature_;
};

}  // namespace estbench

// Each joint oscillating about an offset: q_j(t) = offset_j + r(t) A_j sin(phi_j(t)), where
// phi_j is a sinusoid's or a chirp's phase law and r(t) is a smooth envelope that rises from 0
// to 1 over ramp_in_s and falls back to 0 over the last ramp_out_s, both with the minimum-jerk
// polynomial. So the arm starts at rest at the offsets (position, velocity and acceleration of
// the oscillation all zero), as a real arm must, and ends at rest there if ramp_out_s > 0.
// Derivatives are exact (product rule):
//   qd  = r' A sin(phi) + r A cos(phi) phi'
//   qdd = r'' A sin(phi) + 2 r' A cos(phi) phi' + r A (cos(phi) phi'' - sin(phi) phi'^2)
#pragma once

#include "trajectory/phase_law.hpp"
#include "trajectory/reference_trajectory.hpp"

#include <cstddef>
#include <vector>

namespace estbench {

struct JointOscillation {
    double offset_rad = 0.0;
    double amplitude_rad = 0.0;
    PhaseLaw phase;
};

class OscillationTrajectory final : public ReferenceTrajectory {
public:
    // Throws TrajectoryError if there are no joints, duration_s <= 0, a ramp is negative, or
    // ramp_in_s + ramp_out_s > duration_s.
    OscillationTrajectory(std::vector<JointOscillation> joints, double duration_s,
                          double ramp_in_s, double ramp_out_s);

    std::size_t joint_count() const override { return joints_.size(); }
    double duration_s() const override { return duration_s_; }
    void evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const override;

    // The envelope r(t) and its derivatives.
    ScalarMotion envelope(double t_s) const;
    const std::vector<JointOscillation>& joints() const { return joints_; }

private:
    std::vector<JointOscillation> joints_;
    double duration_s_;
    double ramp_in_s_;
    double ramp_out_s_;
};

}  // namespace estbench

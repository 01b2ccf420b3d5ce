// A reference joint trajectory: what the arm's controller is asked to follow.
// Concrete trajectories (quintic segments, sinusoids, chirps, ...) implement this interface;
// the simulation only evaluates it. C++17-compatible: the Simbody files include it.
#pragma once

#include <cstddef>

namespace estbench {

class ReferenceTrajectory {
public:
    virtual ~ReferenceTrajectory() = default;
    virtual std::size_t joint_count() const = 0;
    // The trajectory is defined on [0, duration_s()] and holds its end state afterwards.
    virtual double duration_s() const = 0;
    // Desired position (rad), velocity (rad/s) and acceleration (rad/s^2) of every joint at
    // time t_s; each array has joint_count() elements. Must be deterministic and thread-safe.
    virtual void evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const = 0;
};

}  // namespace estbench

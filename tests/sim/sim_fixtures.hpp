// Shared by the tests in tests/sim: the shipped Jaco2 description and small analytic reference
// trajectories (each with exact derivatives).
#pragma once

#include "robot/robot_description.hpp"
#include "trajectory/reference_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace estbench::testing {

inline std::string jaco_urdf() { return std::string(ESTBENCH_SOURCE_DIR) + "/robots/jaco2/j2n6s300.urdf"; }
inline std::string jaco_side_file() {
    return std::string(ESTBENCH_SOURCE_DIR) + "/robots/jaco2/j2n6s300_actuators.yaml";
}
inline RobotDescription load_jaco() { return load_robot_description(jaco_urdf(), jaco_side_file()); }

// max |a[i] - b[i]| over two series of one length (two simulations' truths compared).
inline double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
    double out = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) out = std::max(out, std::abs(a[i] - b[i]));
    return out;
}

inline double max_abs(const std::vector<double>& a) {
    double out = 0.0;
    for (const double x : a) out = std::max(out, std::abs(x));
    return out;
}

// q + d, joint by joint: a configuration offset from another.
inline std::vector<double> offset(std::vector<double> q, const std::vector<double>& d) {
    for (std::size_t j = 0; j < q.size(); ++j) q[j] += d[j];
    return q;
}

// Holds q forever.
class HoldTrajectory final : public ReferenceTrajectory {
public:
    HoldTrajectory(std::vector<double> q_rad, double duration_s) : q_(std::move(q_rad)), duration_s_(duration_s) {}
    std::size_t joint_count() const override { return q_.size(); }
    double duration_s() const override { return duration_s_; }
    void evaluate(double, double* q, double* qd, double* qdd) const override {
        for (std::size_t j = 0; j < q_.size(); ++j) q[j] = q_[j], qd[j] = 0.0, qdd[j] = 0.0;
    }

private:
    std::vector<double> q_;
    double duration_s_;
};

// Rest-to-rest minimum-jerk move from `from` to `to` over [start_s, start_s + move_s], holding
// before and after; total duration start_s + move_s + hold_after_s.
class MinimumJerkMove final : public ReferenceTrajectory {
public:
    MinimumJerkMove(std::vector<double> from, std::vector<double> to, double start_s, double move_s,
                    double hold_after_s)
        : from_(std::move(from)), to_(std::move(to)), start_s_(start_s), move_s_(move_s), hold_after_s_(hold_after_s) {}
    std::size_t joint_count() const override { return from_.size(); }
    double duration_s() const override { return start_s_ + move_s_ + hold_after_s_; }
    void evaluate(double t, double* q, double* qd, double* qdd) const override {
        const double s = std::clamp((t - start_s_) / move_s_, 0.0, 1.0);
        const bool moving = t > start_s_ && t < start_s_ + move_s_;
        const double p = s * s * s * (10 - 15 * s + 6 * s * s);
        const double dp = moving ? 30 * s * s * (1 - s) * (1 - s) / move_s_ : 0.0;
        const double ddp = moving ? 60 * s * (1 - s) * (1 - 2 * s) / (move_s_ * move_s_) : 0.0;
        for (std::size_t j = 0; j < from_.size(); ++j) {
            const double d = to_[j] - from_[j];
            q[j] = from_[j] + d * p, qd[j] = d * dp, qdd[j] = d * ddp;
        }
    }

private:
    std::vector<double> from_, to_;
    double start_s_, move_s_, hold_after_s_;
};

// q_j = centre_j + A_j (1 - cos(w_j t)): starts at rest at the centre, smooth forever.
class CosineSwing final : public ReferenceTrajectory {
public:
    CosineSwing(std::vector<double> centre, std::vector<double> amplitude_rad, std::vector<double> frequency_hz,
                double duration_s)
        : centre_(std::move(centre)), amplitude_(std::move(amplitude_rad)), frequency_(std::move(frequency_hz)),
          duration_s_(duration_s) {}
    std::size_t joint_count() const override { return centre_.size(); }
    double duration_s() const override { return duration_s_; }
    void evaluate(double t, double* q, double* qd, double* qdd) const override {
        for (std::size_t j = 0; j < centre_.size(); ++j) {
            const double w = 2 * M_PI * frequency_[j], a = amplitude_[j];
            q[j] = centre_[j] + a * (1 - std::cos(w * t));
            qd[j] = a * w * std::sin(w * t);
            qdd[j] = a * w * w * std::cos(w * t);
        }
    }

private:
    std::vector<double> centre_, amplitude_, frequency_;
    double duration_s_;
};

}  // namespace estbench::testing

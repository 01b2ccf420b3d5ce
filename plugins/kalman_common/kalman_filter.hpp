// The causal Kalman filter of order N (2, 3 or 4 states), one instance per run, every joint
// sharing the covariance recursion. Docs: docs/estimators.md and docs/estimators/<id>.md.
//
// Per sample: predict x- = F(dt) x, correct x = x- + K (y - x-[0]) per joint, with the gain K
// from the covariance recursion (kalman_model.hpp), or, with steady_state = 1, frozen once the
// recursion has converged to the discrete algebraic Riccati solution for the nominal step T
// (riccati.hpp): within 1e-9 of it and no longer moving (see kSwitchTolerance). The frozen gain and
// covariance are the recursion's own last ones, not the Riccati solution itself: for slow
// filters the recursion's floating-point limit lies up to ~1e-10 (relative) from the exact
// solution, and freezing its own value keeps the outputs within 1e-12 of the full recursion.
// Steady state holds while steps stay regular (|dt - T| <= 1e-7 T); an
// irregular step or a gap goes back to the recursion, from the steady covariance, until it
// has converged again. With steady_state = 1 the recursion uses T itself for regular steps (the
// timestamps' rounding would otherwise keep it from converging); with steady_state = 0 it
// uses every actual dt, exactly as the 3-state `kalman` always did.
//
// The per-joint work is structure-of-arrays over joints (one array per state), so the loop is
// a few multiply-adds that the compiler vectorizes across joints.
#pragma once

#include "kalman_model.hpp"
#include "kalman_setup.hpp"
#include "riccati.hpp"

#include <estbench/estimator.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench::kalman {

// When the recursion (on regular steps) counts as converged and its gain is frozen: within
// kSwitchTolerance of the Riccati gain (relative, per component), and either within 1e-12 of
// it, or at a floating-point fixed point (the gain did not change at all), or quiet for
// kQuietSteps steps (no component moved by more than kQuietTolerance relative: a limit cycle
// in the last bits). For slow filters at high rates the recursion's floating-point limit lies
// up to ~1e-10 from the exact Riccati solution, so it may never get within 1e-12 of it.
inline constexpr double kSwitchTolerance = 1e-9;
inline constexpr double kExactTolerance = 1e-12;
inline constexpr double kQuietTolerance = 1e-15;
inline constexpr int kQuietSteps = 64;
inline constexpr double kRegularStep = 1e-7;  // |dt - T| <= kRegularStep * T: a regular step

template <int N>
bool within(const Vector<N>& a, const Vector<N>& b, double relative) {
    for (int i = 0; i < N; ++i)
        if (!(std::fabs(a[i] - b[i]) <= relative * std::fabs(b[i]))) return false;
    return true;
}

// The per-order text of the parameter list.
struct OrderText {
    const char* q_unit;      // unit of q: (highest state's unit)^2
    const char* q_c_unit;    // unit of q_c
    double q_default, q_c_default;
    const char* q_doc;
    const char* q_c_doc;
    double q_low, q_high;    // the tuning range of q (log scale)
};

template <int N>
std::vector<Parameter> family_parameters(const OrderText& text) {
    std::vector<Parameter> parameters = {
        {"q", text.q_unit, text.q_default, 0.0, 1e12, text.q_doc,
         Tuning::log(text.q_low, text.q_high)},
        {"noise_model", "", 0.0, 0.0, 1.0,
         "0 = the paper's per-step Q = diag(0, ..., q); 1 = continuous white noise on the "
         "derivative of the highest state, density q_c"},
        {"q_c", text.q_c_unit, text.q_c_default, 0.0, 1e15, text.q_c_doc},
        {"r", "rad^2", 0.0, 0.0, 1e6,
         "measurement variance R; 0 = from the sensor: d^2/3 + step^2/12"},
        {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6,
         "standard deviation of the initial velocity (0) in P0"},
    };
    if constexpr (N >= 3)
        parameters.push_back({"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9,
                              "standard deviation of the initial acceleration (0) in P0"});
    if constexpr (N >= 4)
        parameters.push_back({"initial_jerk_std", "rad/s^3", 1000.0, 0.0, 1e12,
                              "standard deviation of the initial jerk (0) in P0"});
    parameters.push_back({"steady_state", "", 1.0, 0.0, 1.0,
                          "1 = the Riccati steady-state gain on regular steps once the "
                          "recursion has converged (fast); 0 = the full recursion on every "
                          "step (bit for bit the 3-state filter of estbench 1.0)"});
    return parameters;
}

// The covariance recursion shared by every joint, with the Riccati steady state on regular
// steps: step(dt) returns the gain for the step, and leaves the posterior covariance, the
// prior before it and the innovation variance H P- H' + R readable.
template <int N>
class CovarianceTrack {
public:
    CovarianceTrack(const std::string& id, const ProcessNoise<N>& noise, double r,
                    const Matrix<N>& initial, bool steady_enabled, double period_s)
        : noise_(noise), r_(r), steady_enabled_(steady_enabled), period_s_(period_s),
          covariance_(initial) {
        if (steady_enabled_) {
            if (!(period_s_ > 0.0) || !std::isfinite(period_s_))
                throw std::invalid_argument(id + ": the nominal period must be positive and "
                                                 "finite for steady_state = 1, got " +
                                            number(period_s_) + " s");
            steady_ = solve_steady_state<N>(transition<N>(period_s_), noise_.over(period_s_), r_);
            if (!steady_.converged) steady_enabled_ = false;  // keep the exact recursion
        }
    }

    Vector<N> step(double dt) {
        if constexpr (N == 2) previous_ = covariance_;  // kalman_cv's acceleration needs it
        const bool regular =
            steady_enabled_ && std::fabs(dt - period_s_) <= kRegularStep * period_s_;
        if (in_steady_ && regular) {
            innovation_variance_ = frozen_innovation_variance_;
            return frozen_gain_;
        }
        in_steady_ = false;
        const double covariance_dt = regular ? period_s_ : dt;
        if (covariance_dt != step_s_) {  // irregular steps rebuild F and Q
            step_s_ = covariance_dt;
            transition_ = transition<N>(covariance_dt);
            process_noise_ = noise_.over(covariance_dt);
        }
        Vector<N> gain = predict_and_correct<N>(covariance_, transition_, process_noise_, r_,
                                                &innovation_variance_);
        quiet_steps_ = within<N>(gain, previous_gain_, kQuietTolerance) ? quiet_steps_ + 1 : 0;
        if (regular && within<N>(gain, steady_.gain, kSwitchTolerance) &&
            (gain == previous_gain_ || within<N>(gain, steady_.gain, kExactTolerance) ||
             quiet_steps_ >= kQuietSteps)) {
            in_steady_ = true;  // from now on: this gain, P and S, until an irregular step
            frozen_gain_ = gain;
            frozen_innovation_variance_ = innovation_variance_;
        }
        previous_gain_ = gain;
        return gain;
    }

    const Matrix<N>& covariance() const { return covariance_; }   // posterior P_k
    const Matrix<N>& previous() const { return previous_; }       // P_k-1 (order 2 only)
    double innovation_variance() const { return innovation_variance_; }
    bool in_steady_state() const { return in_steady_; }
    const SteadyState<N>& riccati() const { return steady_; }
    double r() const { return r_; }

private:
    ProcessNoise<N> noise_;
    double r_;
    bool steady_enabled_;
    double period_s_;
    Matrix<N> covariance_, previous_;
    Matrix<N> transition_ = Matrix<N>::Identity();
    Matrix<N> process_noise_ = Matrix<N>::Zero();
    double step_s_ = -1.0;  // the dt that transition_ and process_noise_ were built for
    SteadyState<N> steady_{};
    bool in_steady_ = false;
    Vector<N> previous_gain_ = Vector<N>::Zero();
    double innovation_variance_ = 0.0;
    int quiet_steps_ = 0;
    Vector<N> frozen_gain_ = Vector<N>::Zero();
    double frozen_innovation_variance_ = 0.0;
};

template <int N>
class FamilyFilter {
public:
    static_assert(N >= 2 && N <= 4, "orders 2, 3 and 4");

    FamilyFilter(const Setup& setup, std::string id)
        : id_(std::move(id)), track_(id_, process_noise<N>(setup, id_),
                                     measurement_variance(setup, id_),
                                     initial_covariance<N>(setup, measurement_variance(setup, id_)),
                                     switch_parameter(setup, id_, "steady_state"),
                                     setup.nominal_period_s()),
          period_s_(setup.nominal_period_s()),
          initial_velocity_std_(setup.parameter("initial_velocity_std")) {
        for (auto& state : state_) state.assign(setup.joint_count(), 0.0);
    }

    void update(const Sample& sample, Estimate& estimate) {
        check(sample);
        const std::size_t joints = state_[0].size();
        if (!started_) {
            for (std::size_t c = 0; c < joints; ++c) {
                state_[0][c] = sample.position_rad[c];
                for (int i = 1; i < N; ++i) state_[i][c] = 0.0;
            }
            started_ = true;
            acceleration_variance_ = N == 2 ? 2.0 * initial_velocity_std_ *
                                                  initial_velocity_std_ / (period_s_ * period_s_)
                                            : 0.0;
            write_first(estimate);
        } else {
            const double dt = sample.time_s - previous_time_s_;
            const Vector<N> gain = track_.step(dt);
            if constexpr (N == 2) {
                // Acceleration: the difference of successive posterior velocities. Its error
                // variance is (P11_k + P11_k-1 - 2 C) / dt^2, C = cov(e_k, e_k-1) =
                // [(I - K H) F P_k-1]_11 = P11 - K1 (P01 + dt P11) (of P_k-1).
                const Matrix<N>& before = track_.previous();
                const Matrix<N>& posterior = track_.covariance();
                const double cross =
                    before(1, 1) - gain[1] * (before(0, 1) + dt * before(1, 1));
                acceleration_variance_ =
                    (posterior(1, 1) + before(1, 1) - 2.0 * cross) / (dt * dt);
            }
            if (estimate.position_variance.empty())
                correct_joints<false>(dt, gain, sample.position_rad.data(), estimate);
            else
                correct_joints<true>(dt, gain, sample.position_rad.data(), estimate);
        }
        previous_time_s_ = sample.time_s;
    }

private:
    // x- = F(dt) x and x = x- + K (y - x-[0]) for every joint: per state, the sum
    // x_i + dt x_{i+1} + dt^2/2 x_{i+2} + ... left to right (the 3-state filter's order). The
    // estimate is written in the same pass.
    template <bool kVariances>
    void correct_joints(double dt, const Vector<N>& gain, const double* y, Estimate& estimate) {
        Step step{step_powers<N>(dt), {}, 1.0 / dt, reported_variances()};
        for (int i = 0; i < N; ++i) step.gain[static_cast<std::size_t>(i)] = gain[i];
        double* x[4] = {};
        for (int i = 0; i < N; ++i) x[i] = state_[static_cast<std::size_t>(i)].data();
        correct_and_write<kVariances>(step, state_[0].size(), y, x[0], x[1], x[2], x[3],
                                      estimate.position_rad.data(), estimate.velocity_rad_s.data(),
                                      estimate.acceleration_rad_s2.data(),
                                      estimate.position_variance.data(),
                                      estimate.velocity_variance.data(),
                                      estimate.acceleration_variance.data());
    }

    struct Step {
        std::array<double, N> powers;  // 1, dt, dt^2/2, dt^3/6
        std::array<double, N> gain;
        double inverse_dt;
        std::array<double, 3> variances;  // reported_variances()
    };

    // The variances reported for angle, velocity and acceleration (the same for every joint).
    std::array<double, 3> reported_variances() const {
        const Matrix<N>& posterior = track_.covariance();
        double acceleration = acceleration_variance_;
        if constexpr (N >= 3) acceleration = posterior(2, 2);
        return {posterior(0, 0), posterior(1, 1), acceleration};
    }

    // The loop itself, with every array a restrict parameter (GCC honours restrict on
    // parameters, not on local pointers): the state, the sample and the host's output blocks
    // are distinct, so it vectorizes across joints with no overlap tests.
    template <bool kVariances>
    static void correct_and_write(const Step& step, std::size_t joints,
                                  const double* __restrict y, double* __restrict x0,
                                  double* __restrict x1, double* __restrict x2,
                                  double* __restrict x3, double* __restrict out_angle,
                                  double* __restrict out_velocity,
                                  double* __restrict out_acceleration,
                                  double* __restrict out_angle_variance,
                                  double* __restrict out_velocity_variance,
                                  double* __restrict out_acceleration_variance) {
        const std::array<double, N> c = step.powers;
        const std::array<double, N> k = step.gain;
        const double p0 = step.variances[0], p1 = step.variances[1], p2 = step.variances[2];
        for (std::size_t j = 0; j < joints; ++j) {
            double angle_after, velocity_after, acceleration_after;
            if constexpr (N == 2) {
                const double angle = x0[j] + c[1] * x1[j];
                const double innovation = y[j] - angle;
                angle_after = angle + k[0] * innovation;
                velocity_after = x1[j] + k[1] * innovation;
                acceleration_after = (velocity_after - x1[j]) * step.inverse_dt;
            } else if constexpr (N == 3) {
                const double angle = x0[j] + c[1] * x1[j] + c[2] * x2[j];
                const double velocity = x1[j] + c[1] * x2[j];
                const double innovation = y[j] - angle;
                angle_after = angle + k[0] * innovation;
                velocity_after = velocity + k[1] * innovation;
                acceleration_after = x2[j] + k[2] * innovation;
                x2[j] = acceleration_after;
            } else {
                const double angle = x0[j] + c[1] * x1[j] + c[2] * x2[j] + c[3] * x3[j];
                const double velocity = x1[j] + c[1] * x2[j] + c[2] * x3[j];
                const double acceleration = x2[j] + c[1] * x3[j];
                const double innovation = y[j] - angle;
                angle_after = angle + k[0] * innovation;
                velocity_after = velocity + k[1] * innovation;
                acceleration_after = acceleration + k[2] * innovation;
                x2[j] = acceleration_after;
                x3[j] += k[3] * innovation;
            }
            x0[j] = out_angle[j] = angle_after;
            x1[j] = out_velocity[j] = velocity_after;
            out_acceleration[j] = acceleration_after;
            if constexpr (kVariances) {
                out_angle_variance[j] = p0;
                out_velocity_variance[j] = p1;
                out_acceleration_variance[j] = p2;
            }
        }
    }

    // The first sample's estimate: the measured angle, zero rates, the initial covariance.
    void write_first(Estimate& estimate) const {
        const std::size_t joints = state_[0].size();
        for (std::size_t c = 0; c < joints; ++c) {
            estimate.position_rad[c] = state_[0][c];
            estimate.velocity_rad_s[c] = 0.0;
            estimate.acceleration_rad_s2[c] = 0.0;
        }
        if (estimate.position_variance.empty()) return;
        const std::array<double, 3> p = reported_variances();
        for (std::size_t c = 0; c < joints; ++c) {
            estimate.position_variance[c] = p[0];
            estimate.velocity_variance[c] = p[1];
            estimate.acceleration_variance[c] = p[2];
        }
    }

    // One branch for the usual case. A double is finite unless its 11 exponent bits are all
    // set, and exponent + 1 reaches bit 11 (0x800) only then: OR over the timestamp and every
    // position (an integer reduction, which vectorizes) and test that bit.
    void check(const Sample& sample) const {
        std::uint64_t exponents = exponent_plus_one(sample.time_s);
        for (const double angle : sample.position_rad) exponents |= exponent_plus_one(angle);
        if ((exponents & 0x800u) != 0 || (started_ && !(sample.time_s > previous_time_s_)))
            report_invalid(sample);
    }

    static std::uint64_t exponent_plus_one(double value) {
        return ((std::bit_cast<std::uint64_t>(value) >> 52) & 0x7ffu) + 1;
    }

    [[gnu::cold, noreturn]] void report_invalid(const Sample& sample) const {
        if (!std::isfinite(sample.time_s))
            throw std::invalid_argument(id_ + ": the timestamp is not finite");
        if (started_ && !(sample.time_s > previous_time_s_))
            throw std::invalid_argument(id_ + ": timestamps must strictly increase: t = " +
                                        number(sample.time_s) + " s after " +
                                        number(previous_time_s_) + " s");
        for (std::size_t c = 0; c < sample.position_rad.size(); ++c)
            if (!std::isfinite(sample.position_rad[c]))
                throw std::invalid_argument(id_ + ": the position of joint " +
                                            std::to_string(c + 1) + " is not finite at t = " +
                                            number(sample.time_s) + " s");
        throw std::logic_error(id_ + ": report_invalid called on a valid sample");
    }

    std::string id_;
    CovarianceTrack<N> track_;
    double period_s_;
    double initial_velocity_std_;
    std::array<std::vector<double>, N> state_;  // per state, per joint (structure of arrays)
    double acceleration_variance_ = 0.0;        // order 2
    double previous_time_s_ = 0.0;
    bool started_ = false;
};

}  // namespace estbench::kalman

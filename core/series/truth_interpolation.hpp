// Quintic Hermite interpolation of a truth series between its report times.
//
// On each report interval [t_i, t_i+1] (h = t_i+1 - t_i, s = (t - t_i) / h) the position is the
// unique quintic p(t) with p = q, p' = qd and p'' = qdd at both ends:
//   p(t) = q_i + (q_i+1 - q_i) H5(s) + h qd_i H1(s) + h^2 qdd_i H2(s) + h qd_i+1 H4(s)
//          + h^2 qdd_i+1 H3(s)
// (H0 + H5 = 1 is used so that only the difference q_i+1 - q_i enters: it is exact for nearby
// values, which keeps velocity and acceleration free of cancellation error). Velocity and
// acceleration are p' and p'': one interpolant whose derivatives are mutually consistent.
// The error is O(h^6 q^(6)) for q: below 1e-12 rad for a 1 Hz sine reported at 10 kHz
// (tests/sensor/test_truth_interpolation.cpp). The derivatives amplify the truth's own
// rounding: an error e in one reported q shows as up to ~6e/h^2 in qdd (3e-7 rad/s^2 for
// e = 5e-16 rad at 10 kHz), far below any estimator's error. C++17-compatible.
#pragma once

#include "series/kinematic_series.hpp"

#include <cstddef>
#include <stdexcept>

namespace estbench {

class TruthInterpolationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Weights of the r-th time derivative of p on one interval, for the six interval data
// (q difference, qd_i, qdd_i, qd_i+1, qdd_i+1) plus q_i itself (base: 1 for r = 0, else 0).
struct HermiteWeights {
    double base = 0.0;
    double q_difference = 0.0;
    double velocity_start = 0.0;
    double acceleration_start = 0.0;
    double velocity_end = 0.0;
    double acceleration_end = 0.0;
};

// The basis polynomials' r-th s-derivatives (H0 = 1 - H5 is not needed):
//   H1 = s - 6s^3 + 8s^4 - 3s^5            (qd at the start)
//   H2 = (s^2 - 3s^3 + 3s^4 - s^5) / 2     (qdd at the start)
//   H3 = (s^3 - 2s^4 + s^5) / 2            (qdd at the end)
//   H4 = -4s^3 + 7s^4 - 3s^5               (qd at the end)
//   H5 = 10s^3 - 15s^4 + 6s^5              (q at the end)
struct HermiteBasis {
    double h1, h2, h3, h4, h5;
};

// derivative_order 0..4 (others give zeros; hermite_weights() checks).
inline HermiteBasis hermite_basis(double s, int derivative_order) {
    switch (derivative_order) {
    case 0:
        return {s * (1.0 + s * s * (-6.0 + s * (8.0 - 3.0 * s))),
                0.5 * s * s * (1.0 + s * (-3.0 + s * (3.0 - s))),
                0.5 * s * s * s * (1.0 + s * (-2.0 + s)),
                s * s * s * (-4.0 + s * (7.0 - 3.0 * s)),
                s * s * s * (10.0 + s * (-15.0 + 6.0 * s))};
    case 1:
        return {1.0 + s * s * (-18.0 + s * (32.0 - 15.0 * s)),
                0.5 * s * (2.0 + s * (-9.0 + s * (12.0 - 5.0 * s))),
                0.5 * s * s * (3.0 + s * (-8.0 + 5.0 * s)),
                s * s * (-12.0 + s * (28.0 - 15.0 * s)),
                s * s * (30.0 + s * (-60.0 + 30.0 * s))};
    case 2:
        return {s * (-36.0 + s * (96.0 - 60.0 * s)),
                0.5 * (2.0 + s * (-18.0 + s * (36.0 - 20.0 * s))),
                0.5 * s * (6.0 + s * (-24.0 + 20.0 * s)),
                s * (-24.0 + s * (84.0 - 60.0 * s)),
                s * (60.0 + s * (-180.0 + 120.0 * s))};
    case 3:
        return {-36.0 + s * (192.0 - 180.0 * s),
                0.5 * (-18.0 + s * (72.0 - 60.0 * s)),
                0.5 * (6.0 + s * (-48.0 + 60.0 * s)),
                -24.0 + s * (168.0 - 180.0 * s),
                60.0 + s * (-360.0 + 360.0 * s)};
    case 4:
        return {192.0 - 360.0 * s, 0.5 * (72.0 - 120.0 * s), 0.5 * (-48.0 + 120.0 * s),
                168.0 - 360.0 * s, -360.0 + 720.0 * s};
    default:
        return {0.0, 0.0, 0.0, 0.0, 0.0};
    }
}

// The powers of the interval step that turn s-derivatives into t-derivatives of order r:
// h^-r for the q difference, h^(1-r) for velocities, h^(2-r) for accelerations; base = 1 for
// r = 0. h^0 is exactly 1, so that a report time returns the reported value bit for bit.
struct HermiteScales {
    double position, velocity, acceleration, base;
};
HermiteScales hermite_scales(double h_s, int derivative_order);

inline HermiteWeights hermite_weights(const HermiteBasis& b, const HermiteScales& c) {
    return {c.base, b.h5 * c.position, b.h1 * c.velocity, b.h2 * c.acceleration,
            b.h4 * c.velocity, b.h3 * c.acceleration};
}

// derivative_order 0..4 (position .. snap; throws TruthInterpolationError otherwise);
// s in [0, 1]; h_s > 0.
HermiteWeights hermite_weights(double s, double h_s, int derivative_order);

// A report interval and the position in it: t = t_interval + s * h.
struct TruthLocation {
    std::size_t interval = 0;
    double s = 0.0;
};

class TruthInterpolator {
public:
    // Keeps a reference: `truth` must outlive the interpolator. Needs >= 2 reports with strictly
    // increasing times and q, qd, qdd for every report. Throws TruthInterpolationError.
    explicit TruthInterpolator(const KinematicSeries& truth);

    std::size_t joint_count() const { return joints_; }
    std::size_t report_count() const { return times_.size(); }
    double start_s() const { return times_.front(); }
    double end_s() const { return times_.back(); }
    // Times t_i = start + i * step within 1e-6 step (then locate() is O(1)).
    bool uniform() const { return uniform_; }
    // Mean report step (the exact step when uniform()).
    double report_step_s() const { return step_s_; }
    double report_time_s(std::size_t i) const { return times_[i]; }
    // The report whose time t_s is, for a uniform truth and t_s within 1e-6 steps of a report
    // time (the caller's promise): truncating (t - start) / step + 0.5 is llround's answer
    // there, without its library call or a division.
    std::size_t grid_report(double t_s) const {
        return static_cast<std::size_t>((t_s - times_.front()) * inverse_step_ + 0.5);
    }
    double interval_step_s(std::size_t interval) const {
        return times_[interval + 1] - times_[interval];
    }
    const KinematicSeries& truth() const { return truth_; }

    // Times within 1e-6 report steps of the ends are clamped to them. Throws
    // TruthInterpolationError outside [start_s(), end_s()].
    TruthLocation locate(double t_s) const;

    // The r-th derivative of p for `joint` at `location`, with weights from hermite_weights()
    // for that location's s and interval step.
    double evaluate(const TruthLocation& location, const HermiteWeights& w,
                    std::size_t joint) const {
        const std::size_t a = location.interval * joints_ + joint;
        const std::size_t b = a + joints_;
        const double* q = truth_.position_rad.data.data();
        const double* v = truth_.velocity_rad_s.data.data();
        const double* acc = truth_.acceleration_rad_s2.data.data();
        return w.base * q[a] + w.q_difference * (q[b] - q[a]) + w.velocity_start * v[a] +
               w.acceleration_start * acc[a] + w.velocity_end * v[b] +
               w.acceleration_end * acc[b];
    }

    // The r-th derivative of p for one joint at t_s (r = 0: q, 1: qd, 2: qdd, 3, 4). At a
    // report time, r <= 2 returns the reported value itself.
    double value(std::size_t joint, double t_s, int derivative_order) const;

    // q, qd and qdd of every joint at t_s; each output has joint_count() elements.
    void sample(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const;

private:
    const KinematicSeries& truth_;
    const std::vector<double>& times_;
    std::size_t joints_ = 0;
    bool uniform_ = false;
    double step_s_ = 0.0;
    double inverse_step_ = 0.0;  // 1 / step_s_
};

}  // namespace estbench

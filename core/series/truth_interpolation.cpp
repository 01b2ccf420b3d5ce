#include "series/truth_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace estbench {

namespace {

std::string seconds_text(double t_s) {
    char text[64];
    std::snprintf(text, sizeof text, "%.10g s", t_s);
    return text;
}

// h^e for e in [-4, 2], with h^0 = 1 exactly (so that at a report time the reported value is
// returned bit for bit).
double power_of_step(double h_s, int e) {
    double value = 1.0;
    for (int i = 0; i < (e < 0 ? -e : e); ++i) value *= h_s;
    return e < 0 ? 1.0 / value : value;
}

HermiteBasis hermite_basis_checked(double s, int derivative_order) {
    if (derivative_order < 0 || derivative_order > 4)
        throw TruthInterpolationError("quintic Hermite derivative order " +
                                      std::to_string(derivative_order) +
                                      " is not available (expected 0 to 4)");
    return hermite_basis(s, derivative_order);
}

}  // namespace

HermiteScales hermite_scales(double h_s, int derivative_order) {
    // d^r/dt^r = h^-r d^r/ds^r; the data terms carry h (velocity) and h^2 (acceleration).
    return {power_of_step(h_s, -derivative_order), power_of_step(h_s, 1 - derivative_order),
            power_of_step(h_s, 2 - derivative_order), derivative_order == 0 ? 1.0 : 0.0};
}

HermiteWeights hermite_weights(double s, double h_s, int derivative_order) {
    return hermite_weights(hermite_basis_checked(s, derivative_order),
                           hermite_scales(h_s, derivative_order));
}

TruthInterpolator::TruthInterpolator(const KinematicSeries& truth)
    : truth_(truth), times_(truth.time_s), joints_(truth.joint_count()) {
    const std::size_t n = times_.size();
    if (n < 2)
        throw TruthInterpolationError("the truth has " + std::to_string(n) +
                                      " report(s); interpolation needs at least 2");
    if (joints_ == 0) throw TruthInterpolationError("the truth has no joints");
    const auto check_size = [&](const JointMatrix& m, const char* what) {
        if (m.joint_count != joints_ || m.data.size() != n * joints_)
            throw TruthInterpolationError(std::string("the truth's ") + what + " has " +
                                          std::to_string(m.data.size()) + " values; expected " +
                                          std::to_string(n * joints_) + " (" + std::to_string(n) +
                                          " reports x " + std::to_string(joints_) + " joints)");
    };
    check_size(truth.position_rad, "position");
    check_size(truth.velocity_rad_s, "velocity");
    check_size(truth.acceleration_rad_s2, "acceleration");
    for (std::size_t i = 1; i < n; ++i)
        if (!(times_[i] > times_[i - 1]))
            throw TruthInterpolationError(
                "the truth's report times are not strictly increasing "
                "at report " +
                std::to_string(i) + " (t = " + seconds_text(times_[i]) + " after " +
                seconds_text(times_[i - 1]) + ")");
    if (!std::isfinite(times_.front()) || !std::isfinite(times_.back()))
        throw TruthInterpolationError("the truth's report times are not finite");
    step_s_ = (times_.back() - times_.front()) / static_cast<double>(n - 1);
    inverse_step_ = 1.0 / step_s_;
    uniform_ = true;
    for (std::size_t i = 0; i < n && uniform_; ++i)
        uniform_ = std::abs(times_[i] - (times_.front() + static_cast<double>(i) * step_s_)) <=
                   1e-6 * step_s_;
}

TruthLocation TruthInterpolator::locate(double t_s) const {
    const std::size_t n = times_.size();
    const double tolerance_s = 1e-6 * step_s_;
    if (!(t_s >= times_.front() - tolerance_s && t_s <= times_.back() + tolerance_s))
        throw TruthInterpolationError(
            "time " + seconds_text(t_s) + " is outside the truth's report times [" +
            seconds_text(times_.front()) + ", " + seconds_text(times_.back()) + "]");
    const double t = std::clamp(t_s, times_.front(), times_.back());
    std::size_t i = 0;
    if (uniform_) {
        const double u = (t - times_.front()) / step_s_;
        i = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(n - 2)));
        // The arithmetic guess can be one off near a report time; the actual times decide.
        if (i + 2 < n && t >= times_[i + 1]) ++i;
        if (i > 0 && t < times_[i]) --i;
    } else {
        const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
        i = static_cast<std::size_t>(upper - times_.begin());
        i = i == 0 ? 0 : std::min(i - 1, n - 2);
    }
    return {i, (t - times_[i]) / (times_[i + 1] - times_[i])};
}

double TruthInterpolator::value(std::size_t joint, double t_s, int derivative_order) const {
    if (joint >= joints_)
        throw TruthInterpolationError("joint " + std::to_string(joint) + " does not exist (" +
                                      std::to_string(joints_) + " joints)");
    const TruthLocation location = locate(t_s);
    // The last report time: the reported value itself, not the interpolant's rounding of it.
    if (location.s == 1.0 && derivative_order <= 2) {
        const std::size_t last = (location.interval + 1) * joints_ + joint;
        if (derivative_order == 0) return truth_.position_rad.data[last];
        if (derivative_order == 1) return truth_.velocity_rad_s.data[last];
        return truth_.acceleration_rad_s2.data[last];
    }
    return evaluate(
        location, hermite_weights(location.s, interval_step_s(location.interval), derivative_order),
        joint);
}

void TruthInterpolator::sample(double t_s, double* q_rad, double* qd_rad_s,
                               double* qdd_rad_s2) const {
    const TruthLocation location = locate(t_s);
    if (location.s == 1.0) {
        const std::size_t last = (location.interval + 1) * joints_;
        for (std::size_t j = 0; j < joints_; ++j) {
            q_rad[j] = truth_.position_rad.data[last + j];
            qd_rad_s[j] = truth_.velocity_rad_s.data[last + j];
            qdd_rad_s2[j] = truth_.acceleration_rad_s2.data[last + j];
        }
        return;
    }
    const double h = interval_step_s(location.interval);
    const HermiteWeights w0 = hermite_weights(location.s, h, 0);
    const HermiteWeights w1 = hermite_weights(location.s, h, 1);
    const HermiteWeights w2 = hermite_weights(location.s, h, 2);
    for (std::size_t j = 0; j < joints_; ++j) {
        q_rad[j] = evaluate(location, w0, j);
        qd_rad_s[j] = evaluate(location, w1, j);
        qdd_rad_s2[j] = evaluate(location, w2, j);
    }
}

}  // namespace estbench

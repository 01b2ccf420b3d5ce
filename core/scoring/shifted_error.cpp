#include "scoring/shifted_error.hpp"

#include <cmath>

namespace estbench {

namespace {

struct Sums {
    double squared = 0.0;
    double slope = 0.0;
    double curvature = 0.0;
};

template <bool WithDerivatives>
void accumulate(const TruthInterpolator& truth, const TruthLocation& location,
                const HermiteWeights& w0, const HermiteWeights& w1, double estimate,
                std::size_t joint, Sums& sums) {
    const double error = estimate - truth.evaluate(location, w0, joint);
    sums.squared += error * error;
    if constexpr (WithDerivatives) {
        const double rate = truth.evaluate(location, w1, joint);
        sums.slope += error * rate;
        sums.curvature += rate * rate;
    }
}

template <bool WithDerivatives>
void accumulate_at(const TruthInterpolator& truth, double t_s, double estimate,
                   std::size_t joint, int r, Sums& sums) {
    const TruthLocation location = truth.locate(t_s);
    const double h = truth.interval_step_s(location.interval);
    const HermiteWeights w0 = hermite_weights(location.s, h, r);
    if constexpr (WithDerivatives) {
        accumulate<true>(truth, location, w0, hermite_weights(location.s, h, r + 1), estimate,
                         joint, sums);
    } else {
        accumulate<false>(truth, location, w0, w0, estimate, joint, sums);
    }
}

template <bool WithDerivatives>
Sums sum_errors(const TruthInterpolator& truth, const EstimateInstants& instants,
                const EstimateValues& estimates, std::size_t joint, int r, double tau_s) {
    Sums sums;
    if (instants.report_index == nullptr || !truth.uniform()) {
        for (std::size_t k = 0; k < instants.count; ++k)
            accumulate_at<WithDerivatives>(truth, instants.time_s[k] - tau_s, estimates.at(k),
                                           joint, r, sums);
        return sums;
    }
    // Every instant is a report time: t_k - tau = t_(i_k + m) + s h with the same m and s.
    const double h = truth.report_step_s();
    const double u = -tau_s / h;
    const double whole = std::floor(u);
    const double s = u - whole;
    const auto m = static_cast<std::int64_t>(whole);
    const HermiteWeights w0 = hermite_weights(s, h, r);
    const HermiteWeights w1 = WithDerivatives ? hermite_weights(s, h, r + 1) : w0;
    const auto last_interval = static_cast<std::int64_t>(truth.report_count()) - 2;
    for (std::size_t k = 0; k < instants.count; ++k) {
        const std::int64_t i = instants.report_index[k] + m;
        if (i >= 0 && i <= last_interval) {
            accumulate<WithDerivatives>(truth, {static_cast<std::size_t>(i), s}, w0, w1,
                                        estimates.at(k), joint, sums);
        } else {
            // The last report itself (s == 0 one past the last interval) or a time the caller
            // let fall just outside: the general path clamps and checks.
            accumulate_at<WithDerivatives>(truth, instants.time_s[k] - tau_s, estimates.at(k),
                                           joint, r, sums);
        }
    }
    return sums;
}

}  // namespace

ShiftedError shifted_error(const TruthInterpolator& truth, const EstimateInstants& instants,
                           const EstimateValues& estimates, std::size_t joint,
                           int derivative_order, double tau_s, bool with_derivatives) {
    const Sums sums =
        with_derivatives
            ? sum_errors<true>(truth, instants, estimates, joint, derivative_order, tau_s)
            : sum_errors<false>(truth, instants, estimates, joint, derivative_order, tau_s);
    const double n = static_cast<double>(instants.count);
    return {sums.squared / n, 2.0 * sums.slope / n, 2.0 * sums.curvature / n};
}

}  // namespace estbench

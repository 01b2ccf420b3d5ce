// The mean squared error of one estimated quantity against the truth shifted in time, and its
// first two derivatives in the shift: the function the delay search minimizes.
//
//   f(tau)   = mean_k (xhat_k - x(t_k - tau))^2
//   f'(tau)  = 2 mean_k e_k x'(t_k - tau)          (e_k = xhat_k - x(t_k - tau))
//   f''(tau) ~ 2 mean_k x'(t_k - tau)^2            (Gauss-Newton: the exact f'' also has
//                                                   -2 mean_k e_k x''(t_k - tau))
// where x is the truth interpolant's derivative of order r (1: velocity, 2: acceleration) and
// x' the next one, from one quintic Hermite interpolant. The Gauss-Newton curvature is always
// >= 0 and avoids x'' (for accelerations the interpolant's 4th derivative, which amplifies
// the truth's rounding by ~720/h^4); the term it drops averages out when the errors are
// uncorrelated with x'' and vanishes at a perfect fit.
#pragma once

#include "series/truth_interpolation.hpp"

#include <cstddef>
#include <cstdint>

namespace estbench {

// The estimate instants of a run of samples. When every instant is a truth report time of a
// uniform truth, report_index[k] is its report, and a shift moves every sample by the same
// fraction of a report step: one set of weights serves all samples (the fast path).
struct EstimateInstants {
    const double* time_s = nullptr;
    const std::int64_t* report_index = nullptr;  // nullptr: instants between report times
    std::size_t count = 0;
};

// One estimated quantity: xhat_k = values[k * stride].
struct EstimateValues {
    const double* values = nullptr;
    std::size_t stride = 1;
    double at(std::size_t k) const { return values[k * stride]; }
};

struct ShiftedError {
    double mean_squared = 0.0;  // f
    double slope = 0.0;         // f'  (per s)
    double curvature = 0.0;     // Gauss-Newton f'' (per s^2)
};

// f (and, if with_derivatives, f' and f'') for one joint at shift tau_s. Every t_k - tau_s must
// lie within the truth's report times.
ShiftedError shifted_error(const TruthInterpolator& truth, const EstimateInstants& instants,
                           const EstimateValues& estimates, std::size_t joint,
                           int derivative_order, double tau_s, bool with_derivatives);

}  // namespace estbench

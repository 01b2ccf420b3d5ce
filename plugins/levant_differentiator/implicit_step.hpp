// One step of the implicitly discretized second-order robust exact differentiator (Levant's
// non-recursive form, gains lambda_0 = 1.1, lambda_1 = 2.12, lambda_2 = 2):
//
//   continuous:  z0' = -l2 L^(1/3) [e]^(2/3) + z1,  z1' = -l1 L^(2/3) [e]^(1/3) + z2,
//                z2' in -l0 L Sign(e),   e = z0 - f,  [e]^p = |e|^p sign(e)
//   discrete, over a step tau to the new sample f_k, injections u evaluated at the NEW error
//   e_k = z0_k - f_k (implicit), the integrator chain propagated exactly (Taylor terms):
//     z2_k = z2 + tau u2
//     z1_k = z1 + tau z2 + tau u1 + tau^2 u2
//     z0_k = z0 + tau z1 + tau^2/2 z2 + tau u0 + tau^2 u1 + tau^3 u2
//   so that e_k = w + tau u0 + tau^2 u1 + tau^3 u2 with w = z0 + tau z1 + tau^2/2 z2 - f_k.
//
// With e_k = L tau^3 xi and omega = w / (L tau^3) the inclusion is scale-free:
//   xi + l2 [xi]^(2/3) + l1 [xi]^(1/3) + l0 Sign(xi) ∋ omega,
// whose left side is monotone: xi = 0 when |omega| <= l0 (then u2 = -w / tau^3, u0 = u1 = 0: the
// step puts z0 on the sample), else xi = sign(omega) y^3 with y > 0 the one positive root of
// y^3 + l2 y^2 + l1 y = |omega| - l0. See docs/estimators/levant_differentiator.md.
#pragma once

#include <algorithm>
#include <cmath>

namespace estbench::levant {

inline constexpr double kLambda0 = 1.1, kLambda1 = 2.12, kLambda2 = 2.0;

// The positive root of y^3 + l2 y^2 + l1 y = r, r > 0: Newton from above (the cubic is convex
// and increasing on y > 0, so the iterates decrease monotonically to the root).
inline double positive_root(double r) {
    double y = std::min(std::cbrt(r), r / kLambda1);
    for (int iteration = 0; iteration < 60; ++iteration) {
        const double g = ((y + kLambda2) * y + kLambda1) * y - r;
        const double slope = (3.0 * y + 2.0 * kLambda2) * y + kLambda1;
        const double next = y - g / slope;
        if (!(next < y)) break;  // no more progress from above: converged to rounding
        y = next;
    }
    return y;
}

struct State {
    double z0 = 0.0, z1 = 0.0, z2 = 0.0;  // rad, rad/s, rad/s^2
};

// One step of tau seconds to the measurement f (rad), for the bound L (rad/s^3).
inline void step(State& z, double tau, double f, double lipschitz) {
    const double tau2 = tau * tau, tau3 = tau2 * tau;
    const double w = z.z0 + tau * z.z1 + 0.5 * tau2 * z.z2 - f;
    const double scale = lipschitz * tau3;  // rad
    const double omega = w / scale;
    double u0 = 0.0, u1 = 0.0, u2;
    const bool on_sample = std::fabs(omega) <= kLambda0;
    if (on_sample) {
        u2 = -w / tau3;
    } else {
        const double sign = omega > 0.0 ? 1.0 : -1.0;
        const double y = positive_root(std::fabs(omega) - kLambda0);
        u0 = -kLambda2 * lipschitz * tau2 * sign * y * y;
        u1 = -kLambda1 * lipschitz * tau * sign * y;
        u2 = -kLambda0 * lipschitz * sign;
    }
    const double z1 = z.z1 + tau * z.z2 + tau * u1 + tau2 * u2;
    // On the sample (xi = 0) z0 is f itself, not f up to the rounding of the sum.
    z.z0 = on_sample
               ? f
               : z.z0 + tau * z.z1 + 0.5 * tau2 * z.z2 + tau * u0 + tau2 * u1 + tau3 * u2;
    z.z2 += tau * u2;
    z.z1 = z1;
}

}  // namespace estbench::levant

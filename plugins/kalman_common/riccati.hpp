// Steady state of the Kalman family for a fixed step: the stabilizing solution of the filter's
// discrete algebraic Riccati equation (DARE) for the prior covariance X,
//   X = F X F' - F X H' (H X H' + r)^-1 H X F' + Q,   H = [1, 0, ...],
// by the structure-preserving doubling algorithm (SDA; Chu, Fan and Lin, "A structure-
// preserving doubling algorithm for discrete-time algebraic Riccati equations", 2005), applied
// to the dual (control-form) equation with A = F', B = H', G = B r^-1 B'. Each doubling step
// squares the closed-loop contraction, so a few dozen steps reach machine precision even at
// 10 kHz, where the plain recursion needs thousands of steps.
#pragma once

#include "kalman_model.hpp"

#include <Eigen/LU>

#include <cmath>

namespace estbench::kalman {

template <int N>
struct SteadyState {
    Vector<N> gain;        // K = X H' / (H X H' + r)
    Matrix<N> prior;       // X
    Matrix<N> posterior;   // (I - K H) X (I - K H)' + r K K'
    int doubling_steps = 0;
    bool converged = false;
};

template <int N>
SteadyState<N> solve_steady_state(const Matrix<N>& f, const Matrix<N>& q, double r) {
    Matrix<N> a = f.transpose();
    Matrix<N> g = Matrix<N>::Zero();
    g(0, 0) = 1.0 / r;
    Matrix<N> h = q;
    const Matrix<N> identity = Matrix<N>::Identity();
    SteadyState<N> out;
    for (int step = 1; step <= 200; ++step) {
        const Eigen::PartialPivLU<Matrix<N>> w(identity + g * h);
        const Matrix<N> w_a = w.solve(a);                    // (I + G H)^-1 A
        const Matrix<N> w_g = w.solve(g);                    // (I + G H)^-1 G
        const Matrix<N> h_next = h + a.transpose() * h * w_a;
        const Matrix<N> g_next = g + a * w_g * a.transpose();
        a = a * w_a;
        const double change = (h_next - h).cwiseAbs().maxCoeff();
        h = 0.5 * (h_next + h_next.transpose());
        g = 0.5 * (g_next + g_next.transpose());
        out.doubling_steps = step;
        if (change <= 1e-15 * h.cwiseAbs().maxCoeff() || !h.allFinite()) {
            out.converged = h.allFinite();
            break;
        }
    }
    out.prior = h;
    out.gain = h.col(0) / (h(0, 0) + r);
    out.posterior = corrected<N>(h, out.gain, r);
    return out;
}

}  // namespace estbench::kalman

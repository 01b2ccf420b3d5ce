// The steady-state Kalman gain of the constant-acceleration (triple-integrator) model with
// per-step process noise Q = diag(0, 0, q) and measurement variance R, as the dimensionless
// alpha-beta-gamma gains of one tracking index.
//
// Scaling the state by the step T, (x, T v, T^2 a), makes F = [[1, 1, 1/2], [0, 1, 1], [0, 0, 1]]
// and Q / R = diag(0, 0, Lambda^2) with the tracking index Lambda = sqrt(q) T^2 / sqrt(R) (Kalata
// 1984's index for this model): the steady-state filter depends on Lambda alone. Its gain in
// physical units is K = [alpha, beta / T, gamma / (2 T^2)] (Bar-Shalom, Li and Kirubarajan's
// convention for gamma).
//
// The prior covariance solves the discrete algebraic Riccati equation
//   P = F P F' - F P H' (H P H' + 1)^-1 H P F' + Q,   H = [1, 0, 0],
// solved by the structure-preserving doubling algorithm (Chu, Fan and Lin 2005), which reaches a
// horizon of 2^k steps after k iterations: the plain recursion would need ~10^5 steps for the
// tracking indices of 10 kHz sampling.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>

namespace estbench::alpha_beta_gamma {

struct Gains {
    double alpha = 0.0, beta = 0.0, gamma = 0.0;
};

inline Gains steady_state_gains(double tracking_index) {
    if (!(tracking_index > 0.0) || !std::isfinite(tracking_index))
        throw std::invalid_argument("alpha_beta_gamma: the tracking index must be positive and "
                                    "finite");
    using Matrix3 = Eigen::Matrix3d;
    Matrix3 f;
    f << 1.0, 1.0, 0.5, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0;
    // X = A' X (I + G X)^-1 A + H0 with A = F', G = H' R^-1 H, H0 = Q.
    Matrix3 a = f.transpose();
    Matrix3 g = Matrix3::Zero();
    g(0, 0) = 1.0;
    Matrix3 h = Matrix3::Zero();
    h(2, 2) = tracking_index * tracking_index;
    const Matrix3 identity = Matrix3::Identity();
    Eigen::Vector3d gain = Eigen::Vector3d::Zero();
    for (int iteration = 0; iteration < 200; ++iteration) {
        const Matrix3 w = (identity + g * h).inverse();
        const Matrix3 a_next = a * w * a;
        const Matrix3 g_next = g + a * w * g * a.transpose();
        const Matrix3 h_next = h + a.transpose() * h * w * a;
        a = a_next;
        g = g_next;
        h = 0.5 * (h_next + h_next.transpose());
        // Converged when every gain component has stopped moving (P's entries differ by many
        // orders of magnitude, so a norm of P would stop too early for the small ones).
        const Eigen::Vector3d next = h.col(0) / (h(0, 0) + 1.0);
        const bool settled = ((next - gain).array().abs() <= 1e-15 * next.array().abs()).all();
        gain = next;
        if (settled) break;
    }
    if (!gain.allFinite() || !(gain[0] > 0.0 && gain[0] < 1.0))
        throw std::invalid_argument("alpha_beta_gamma: no steady-state gain for tracking index " +
                                    std::to_string(tracking_index));
    return {gain[0], gain[1], 2.0 * gain[2]};
}

}  // namespace estbench::alpha_beta_gamma

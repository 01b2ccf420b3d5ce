// The Kalman family's model, templated on the order N (the number of states): N = 2 constant
// velocity (angle, velocity), N = 3 constant acceleration (+ acceleration: the seed paper's
// triple integrator), N = 4 constant jerk (+ jerk). One position measurement, H = [1, 0, ...].
//
// Transition over a step dt: F(dt)_ij = dt^(j-i) / (j-i)! for j >= i (upper triangular).
// Process noise, by noise model:
//   per_step:   Q = diag(0, ..., 0, q dt/T): the paper's Q = diag(0, 0, q) at dt = T, growing in
//               proportion to time over a gap (a random walk of the highest state).
//   continuous: white noise of spectral density q_c on the derivative of the highest state,
//               integrated exactly over dt: Q_ij = q_c dt^m / (m (N-1-i)! (N-1-j)!),
//               m = 2N - 1 - i - j.
// The covariance depends only on the steps, R, Q and P0, never on the measurements, so one
// covariance recursion serves every joint.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace estbench::kalman {

template <int N>
using Matrix = Eigen::Matrix<double, N, N>;
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;

enum class NoiseModel {
    per_step = 0,    // the seed paper: Q = diag(0, ..., 0, q) per nominal step T
    continuous = 1,  // white noise on the derivative of the highest state, density q_c
};

// dt^k / k! for k = 0 .. N-1, computed as the 3-state filter always has (0.5 * dt * dt), so
// that its arithmetic stays bit for bit what it was.
template <int N>
std::array<double, N> step_powers(double dt) {
    std::array<double, N> c{};
    c[0] = 1.0;
    if constexpr (N > 1) c[1] = dt;
    if constexpr (N > 2) c[2] = 0.5 * dt * dt;
    if constexpr (N > 3) c[3] = dt * dt * dt / 6.0;
    return c;
}

template <int N>
Matrix<N> transition(double dt) {
    const std::array<double, N> c = step_powers<N>(dt);
    Matrix<N> f = Matrix<N>::Zero();
    for (int i = 0; i < N; ++i)
        for (int j = i; j < N; ++j) f(i, j) = c[static_cast<std::size_t>(j - i)];
    return f;
}

inline constexpr double factorial(int k) { return k <= 1 ? 1.0 : k * factorial(k - 1); }

template <int N>
struct ProcessNoise {
    NoiseModel model = NoiseModel::per_step;
    double q = 0.01;    // (unit of state N-1)^2 per nominal step (per_step)
    double q_c = 0.5;   // (unit of state N-1 / s)^2 / Hz (continuous)
    double nominal_period_s = 0.02;

    Matrix<N> over(double dt) const {
        Matrix<N> noise = Matrix<N>::Zero();
        if (model == NoiseModel::per_step) {
            noise(N - 1, N - 1) = q * dt / nominal_period_s;
            return noise;
        }
        // dt^1 .. dt^(2N-1) by repeated products (dt2 = dt * dt, dt3 = dt2 * dt, ...).
        std::array<double, 2 * N> power{};
        power[0] = 1.0;
        power[1] = dt;
        for (int m = 2; m < 2 * N; ++m) power[static_cast<std::size_t>(m)] =
            power[static_cast<std::size_t>(m - 1)] * dt;
        for (int i = 0; i < N; ++i)
            for (int j = 0; j < N; ++j) {
                const int m = 2 * N - 1 - i - j;
                noise(i, j) = power[static_cast<std::size_t>(m)] /
                              (m * factorial(N - 1 - i) * factorial(N - 1 - j));
            }
        return q_c * noise;
    }
};

// Predicts P over dt and corrects it with a position measurement of variance r, in Joseph
// form (stays symmetric positive definite over millions of steps). Returns the gain K, and
// H P- H' + R in *innovation_variance_out when given.
template <int N>
Vector<N> predict_and_correct(Matrix<N>& covariance, const Matrix<N>& f, const Matrix<N>& q,
                              double r, double* innovation_variance_out = nullptr) {
    const Matrix<N> prior = f * covariance * f.transpose() + q;
    const double innovation_variance = prior(0, 0) + r;
    if (innovation_variance_out != nullptr) *innovation_variance_out = innovation_variance;
    const Vector<N> gain = prior.col(0) / innovation_variance;
    Matrix<N> i_minus_kh = Matrix<N>::Identity();
    i_minus_kh.col(0) -= gain;
    const Matrix<N> posterior =
        i_minus_kh * prior * i_minus_kh.transpose() + (r * gain) * gain.transpose();
    covariance = 0.5 * (posterior + posterior.transpose());
    return gain;
}

// The posterior covariance of a prior P- after one correction with gain K (Joseph form).
template <int N>
Matrix<N> corrected(const Matrix<N>& prior, const Vector<N>& gain, double r) {
    Matrix<N> i_minus_kh = Matrix<N>::Identity();
    i_minus_kh.col(0) -= gain;
    const Matrix<N> posterior =
        i_minus_kh * prior * i_minus_kh.transpose() + (r * gain) * gain.transpose();
    return 0.5 * (posterior + posterior.transpose());
}

}  // namespace estbench::kalman

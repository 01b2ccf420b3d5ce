// The Rauch-Tung-Striebel smoother of the Kalman family's model (order N), over a whole log:
// the forward filter exactly as kalman_filter.hpp runs it without steady state (same start,
// same recursion on the actual steps), then the backward pass (Rauch, Tung and Striebel 1965)
//   C_k = P_k F_{k+1}' (P-_{k+1})^-1
//   xs_k = x_k + C_k (xs_{k+1} - x-_{k+1}),   Ps_k = P_k + C_k (Ps_{k+1} - P-_{k+1}) C_k'.
// The covariances depend only on the steps, so one forward and one backward covariance pass
// serve every joint. Order 2 has no acceleration state: its acceleration is the forward
// difference of smoothed velocities (the backward one at the last sample), with its exact
// variance from the lag-one smoothed cross-covariance Cov(x_k, x_k+1 | Y) = C_k Ps_{k+1}.
#pragma once

#include "kalman_model.hpp"

#include <Eigen/Cholesky>

#include <cstddef>
#include <vector>

namespace estbench::kalman {

struct LogArrays {
    std::size_t samples = 0, joints = 0;
    const double* time_s = nullptr;        // samples, strictly increasing
    const double* position_rad = nullptr;  // samples * joints, sample-major
};

// Outputs, sample-major (samples * joints each); variances may be null.
struct SmoothedArrays {
    double* position = nullptr;
    double* velocity = nullptr;
    double* acceleration = nullptr;
    double* position_variance = nullptr;
    double* velocity_variance = nullptr;
    double* acceleration_variance = nullptr;
};

template <int N>
void rts_smooth(const LogArrays& log, const ProcessNoise<N>& noise, double r,
                const Matrix<N>& initial_covariance, const SmoothedArrays& out) {
    const std::size_t n = log.samples, joints = log.joints;
    if (n == 0) return;
    // Forward: posterior P_k and x_k, prior P-_k and x-_k (k >= 1), per sample.
    std::vector<Matrix<N>> posterior(n), prior(n);
    std::vector<double> x(n * joints * N), x_prior(n * joints * N);  // [k][joint][state]
    auto at = [&](std::vector<double>& v, std::size_t k, std::size_t j) {
        return v.data() + (k * joints + j) * N;
    };
    posterior[0] = initial_covariance;
    prior[0] = initial_covariance;
    for (std::size_t j = 0; j < joints; ++j) {
        double* s = at(x, 0, j);
        s[0] = log.position_rad[j];
        for (int i = 1; i < N; ++i) s[i] = 0.0;
    }
    for (std::size_t k = 1; k < n; ++k) {
        const double dt = log.time_s[k] - log.time_s[k - 1];
        const Matrix<N> f = transition<N>(dt);
        prior[k] = f * posterior[k - 1] * f.transpose() + noise.over(dt);
        posterior[k] = posterior[k - 1];
        const Vector<N> gain = predict_and_correct<N>(posterior[k], f, noise.over(dt), r);
        for (std::size_t j = 0; j < joints; ++j) {
            const Eigen::Map<const Vector<N>> previous(at(x, k - 1, j));
            Eigen::Map<Vector<N>> predicted(at(x_prior, k, j));
            Eigen::Map<Vector<N>> current(at(x, k, j));
            predicted = f * previous;
            current = predicted + gain * (log.position_rad[k * joints + j] - predicted[0]);
        }
    }
    // Backward: smoothed states overwrite x; smoothed covariances overwrite posterior; the
    // lag-one cross-covariances (order 2 only) are kept for the acceleration's variance.
    std::vector<Matrix<N>> cross(N == 2 ? n : 0);
    for (std::size_t k = n - 1; k-- > 0;) {
        const double dt = log.time_s[k + 1] - log.time_s[k];
        const Matrix<N> f = transition<N>(dt);
        // C = P F' (P-)^-1, i.e. C' = (P-)^-1 (F P), by a Cholesky solve (P- is SPD).
        const Matrix<N> c = prior[k + 1].ldlt().solve(f * posterior[k]).transpose();
        for (std::size_t j = 0; j < joints; ++j) {
            const Eigen::Map<const Vector<N>> next(at(x, k + 1, j));
            const Eigen::Map<const Vector<N>> predicted(at(x_prior, k + 1, j));
            Eigen::Map<Vector<N>> current(at(x, k, j));
            current += c * (next - predicted);
        }
        const Matrix<N> smoothed =
            posterior[k] + c * (posterior[k + 1] - prior[k + 1]) * c.transpose();
        if constexpr (N == 2) cross[k] = c * posterior[k + 1];
        posterior[k] = 0.5 * (smoothed + smoothed.transpose());
    }
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < joints; ++j) {
            const std::size_t o = k * joints + j;
            const double* s = at(x, k, j);
            out.position[o] = s[0];
            out.velocity[o] = s[1];
            if (out.position_variance) {
                out.position_variance[o] = posterior[k](0, 0);
                out.velocity_variance[o] = posterior[k](1, 1);
            }
            if constexpr (N >= 3) {
                out.acceleration[o] = s[2];
                if (out.acceleration_variance) out.acceleration_variance[o] = posterior[k](2, 2);
            } else {
                // Forward difference over [k, k+1]; at the last sample, the one over [k-1, k].
                const std::size_t a = (k + 1 < n) ? k : (n >= 2 ? k - 1 : k);
                const std::size_t b = (k + 1 < n) ? k + 1 : k;
                if (a == b) {
                    out.acceleration[o] = 0.0;
                    if (out.acceleration_variance)
                        out.acceleration_variance[o] = posterior[k](1, 1);
                    continue;
                }
                const double dt = log.time_s[b] - log.time_s[a];
                out.acceleration[o] = (at(x, b, j)[1] - at(x, a, j)[1]) / dt;
                if (out.acceleration_variance)
                    out.acceleration_variance[o] =
                        (posterior[a](1, 1) + posterior[b](1, 1) - 2.0 * cross[a](1, 1)) /
                        (dt * dt);
            }
        }
}

}  // namespace estbench::kalman

// Checks shared by the Kalman family's tests (kalman_cv, kalman, kalman_cj, kalman_rts,
// kalman_adaptive): data drawn from the family's own model with a seeded generator, and the
// normalized estimation error squared (NEES) of each reported component.
#pragma once

#include "estimators/plugin_runner.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace estbench::test {

// A trajectory of the order-n chain of integrators driven by white noise on its highest
// derivative (per-step Q = diag(0, ..., q) at the nominal step, written out here from the
// model's definition), measured with N(0, r) noise. Joint c uses seed + c.
struct ModelData {
    Signal measured;
    std::vector<std::vector<double>> position, velocity, acceleration;  // truth [joint][sample]
};

inline ModelData draw_from_model(int order, std::size_t joints, std::size_t samples,
                                 double period_s, double q, double r, std::uint64_t seed) {
    ModelData data;
    data.measured.time_s = regular_times(samples, period_s, 0.0);
    for (std::size_t c = 0; c < joints; ++c) {
        std::mt19937_64 rng(seed + c);
        std::normal_distribution<double> normal(0.0, 1.0);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(order);
        x[0] = 0.3;
        if (order > 1) x[1] = 0.5;
        std::vector<double> y, p, v, a;
        double previous_velocity = x[1];
        for (std::size_t k = 0; k < samples; ++k) {
            if (k > 0) {
                Eigen::VectorXd next = x;
                for (int i = 0; i < order; ++i) {
                    double term = 1.0, sum = x[i];
                    for (int j = i + 1; j < order; ++j) {
                        term *= period_s / (j - i);
                        sum += term * x[j];
                    }
                    next[i] = sum;
                }
                next[order - 1] += std::sqrt(q) * normal(rng);
                previous_velocity = x[1];
                x = next;
            }
            y.push_back(x[0] + std::sqrt(r) * normal(rng));
            p.push_back(x[0]);
            v.push_back(x[1]);
            a.push_back(order > 2 ? x[2] : (x[1] - previous_velocity) / period_s);
        }
        data.measured.position_rad.push_back(y);
        data.position.push_back(p);
        data.velocity.push_back(v);
        data.acceleration.push_back(a);
    }
    return data;
}

// Mean of (estimate - truth)^2 / variance over every joint and every sample from `first` on.
inline double nees(const std::vector<std::vector<double>>& estimate,
                   const std::vector<std::vector<double>>& truth,
                   const std::vector<std::vector<double>>& variance, std::size_t first) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t c = 0; c < estimate.size(); ++c)
        for (std::size_t k = first; k < estimate[c].size(); ++k) {
            const double e = estimate[c][k] - truth[c][k];
            sum += e * e / variance[c][k];
            ++count;
        }
    return sum / static_cast<double>(count);
}

}  // namespace estbench::test

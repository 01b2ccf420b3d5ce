// The Kalman family's RTS smoother (plugins/kalman_common/rts_smoother.hpp, the algorithm of
// the kalman_rts plugin) against an independent formulation written here: the batch least-
// squares (information) form over the whole log. The unknowns are the initial state and the
// process noise of every step, z = (x_0, u_1, ..., u_n-1), x_k = F_k x_k-1 + L_k u_k with
// L_k L_k' = Q_k, prior x_0 ~ N((y_0, 0, ...), P0) and u_k ~ N(0, I) (Q may be singular: the
// per-step model), measurements y_k = x_k[0] + e_k for k >= 1. The posterior of z is Gaussian
// with information A = prior information + sum H_k' H_k / r; smoothed x_k = M_k z_hat and its
// covariance M_k A^-1 M_k'. Then the plugin through the host: its smoothed velocity beats
// the causal filter's on noisy data.
#include "estimators/kalman_family_checks.hpp"
#include "estimators/plugin_runner.hpp"
#include "kalman_common/rts_smoother.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace estbench::test {
namespace {

using namespace estbench::kalman;

struct Dense {
    std::vector<Eigen::MatrixXd> m;  // x_k = m[k] z
    Eigen::VectorXd z;               // posterior mean
    Eigen::MatrixXd covariance;      // posterior covariance of z
};

template <int N>
Dense batch_solution(const std::vector<double>& t, const std::vector<double>& y,
                     const ProcessNoise<N>& noise, double r, const Matrix<N>& p0) {
    const std::size_t n = t.size();
    const int dim = static_cast<int>(N * n);
    Dense d;
    Eigen::MatrixXd m0 = Eigen::MatrixXd::Zero(N, dim);
    m0.leftCols(N).setIdentity();
    d.m.push_back(m0);
    for (std::size_t k = 1; k < n; ++k) {
        const double dt = t[k] - t[k - 1];
        Eigen::MatrixXd f = Eigen::MatrixXd::Identity(N, N);
        for (int i = 0; i < N; ++i)
            for (int j = i + 1; j < N; ++j) f(i, j) = std::pow(dt, j - i) / std::tgamma(j - i + 1);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
            Eigen::MatrixXd(noise.over(dt)));
        const Eigen::MatrixXd l =
            eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
        Eigen::MatrixXd mk = f * d.m.back();
        mk.middleCols(static_cast<int>(N * k), N) += l;
        d.m.push_back(mk);
    }
    Eigen::MatrixXd information = Eigen::MatrixXd::Identity(dim, dim);
    const Eigen::MatrixXd p0_inverse = Eigen::MatrixXd(p0).inverse();
    information.topLeftCorner(N, N) = p0_inverse;
    Eigen::VectorXd m0_mean = Eigen::VectorXd::Zero(N);
    m0_mean[0] = y[0];
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(dim);
    rhs.head(N) = p0_inverse * m0_mean;
    for (std::size_t k = 1; k < n; ++k) {
        const Eigen::RowVectorXd h = d.m[k].row(0);
        information += h.transpose() * h / r;
        rhs += h.transpose() * y[k] / r;
    }
    d.covariance = information.inverse();
    d.z = information.ldlt().solve(rhs);
    return d;
}

template <int N>
void expect_smoother_equals_batch(NoiseModel model) {
    SCOPED_TRACE(::testing::Message() << "order " << N << ", model " << static_cast<int>(model));
    const double period = 0.02, r = 1e-4;
    const std::vector<std::size_t> gap = {9, 10, 11};
    const Signal s = drop_samples(
        [&] {
            Signal full = sample_signal(jittered_times(30, 0.4, 8, period, 0.1),
                                        [](double t) { return std::sin(3.0 * t); });
            UniformNoise noise(0.01, 3);
            for (double& v : full.position_rad[0]) v += noise();
            return full;
        }(),
        gap);
    ProcessNoise<N> noise;
    noise.model = model;
    noise.q = N == 2 ? 0.05 : N == 3 ? 2.0 : 50.0;
    noise.q_c = noise.q / period;
    noise.nominal_period_s = period;
    Vector<N> diagonal;
    diagonal[0] = r;
    for (int i = 1; i < N; ++i) diagonal[i] = std::pow(10.0, i);
    const Matrix<N> p0 = diagonal.asDiagonal();
    const std::size_t n = s.samples();
    std::vector<double> p(n), v(n), a(n), pv(n), vv(n), av(n);
    rts_smooth<N>({n, 1, s.time_s.data(), s.position_rad[0].data()}, noise, r, p0,
                  {p.data(), v.data(), a.data(), pv.data(), vv.data(), av.data()});
    const Dense d = batch_solution<N>(s.time_s, s.position_rad[0], noise, r, p0);
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::VectorXd x = d.m[k] * d.z;
        const Eigen::MatrixXd c = d.m[k] * d.covariance * d.m[k].transpose();
        EXPECT_NEAR(p[k], x[0], 1e-9) << "k = " << k;
        EXPECT_NEAR(v[k], x[1], 1e-8) << "k = " << k;
        EXPECT_NEAR(pv[k], c(0, 0), 1e-7 * c(0, 0)) << "k = " << k;
        EXPECT_NEAR(vv[k], c(1, 1), 1e-7 * c(1, 1)) << "k = " << k;
        if constexpr (N >= 3) {
            EXPECT_NEAR(a[k], x[2], 1e-7) << "k = " << k;
            EXPECT_NEAR(av[k], c(2, 2), 1e-7 * c(2, 2)) << "k = " << k;
        } else {
            const std::size_t lo = k + 1 < n ? k : k - 1, hi = lo + 1;
            const double dt = s.time_s[hi] - s.time_s[lo];
            const Eigen::RowVectorXd diff = (d.m[hi].row(1) - d.m[lo].row(1)) / dt;
            EXPECT_NEAR(a[k], diff * d.z, 1e-7) << "k = " << k;
            const double var = diff * d.covariance * diff.transpose();
            EXPECT_NEAR(av[k], var, 1e-7 * var) << "k = " << k;
        }
    }
}

TEST(KalmanRtsSmoother, EqualsTheBatchLeastSquaresSolutionOverIrregularStepsAndGaps) {
    for (NoiseModel model : {NoiseModel::per_step, NoiseModel::continuous}) {
        expect_smoother_equals_batch<2>(model);
        expect_smoother_equals_batch<3>(model);
        expect_smoother_equals_batch<4>(model);
    }
}

// The smoother's last sample is the filter's last estimate (no future to use).
TEST(KalmanRtsSmoother, LastSampleIsTheFiltersEstimate) {
    const Signal s = sample_signal(regular_times(200, 0.02, 0.0), [](double t) {
        return std::sin(2.0 * t);
    });
    ProcessNoise<3> noise;
    const double r = 1e-4;
    const Matrix<3> p0 = Vector<3>(r, 100.0, 1e4).asDiagonal();
    std::vector<double> p(200), v(200), a(200);
    rts_smooth<3>({200, 1, s.time_s.data(), s.position_rad[0].data()}, noise, r, p0,
                  {p.data(), v.data(), a.data(), nullptr, nullptr, nullptr});
    RunOptions options;
    options.settings = {{"r", r}, {"steady_state", 0}};
    const Trace filter = run_plugin("kalman", s, options);
    EXPECT_NEAR(v.back(), filter.velocity[0].back(), 1e-12);
    EXPECT_NEAR(a.back(), filter.acceleration[0].back(), 1e-10);
}

// On a noisy sine (the paper's noise, 50 Hz, and 1 kHz), the smoother's velocity and
// acceleration RMSE are below the causal filter's of the same order and q (a smoother that
// loses to its own filter is wrong).
template <int N>
void expect_smoother_beats_filter(const char* filter_id, double rate_hz, double q) {
    SCOPED_TRACE(::testing::Message() << filter_id << " at " << rate_hz << " Hz, q = " << q);
    const std::size_t n = static_cast<std::size_t>(10.0 * rate_hz);
    Signal s = sample_signal(regular_times(n, 1.0 / rate_hz, 0.0),
                             [](double t) { return 0.6 * std::sin(2.0 * t); });
    UniformNoise noise(0.026, 12);
    for (double& v : s.position_rad[0]) v += noise();
    const double r = 0.026 * 0.026 / 3.0;
    ProcessNoise<N> model;
    model.q = q;
    model.nominal_period_s = 1.0 / rate_hz;
    Vector<N> diagonal = Vector<N>::Constant(100.0);
    diagonal[0] = r;
    if constexpr (N >= 2) diagonal[1] = 100.0;
    if constexpr (N >= 3) diagonal[2] = 1e4;
    if constexpr (N >= 4) diagonal[3] = 1e6;
    std::vector<double> p(n), v(n), a(n);
    rts_smooth<N>({n, 1, s.time_s.data(), s.position_rad[0].data()}, model, r,
                  diagonal.asDiagonal(), {p.data(), v.data(), a.data(), nullptr, nullptr, nullptr});
    RunOptions options = with_bound(0.026, {{"q", q}});
    const Trace filter = run_plugin(filter_id, s, options);
    double smoothed_v = 0, filtered_v = 0, smoothed_a = 0, filtered_a = 0;
    for (std::size_t k = n / 10; k < n; ++k) {
        const double t = s.time_s[k];
        const double tv = 1.2 * std::cos(2.0 * t), ta = -2.4 * std::sin(2.0 * t);
        smoothed_v += (v[k] - tv) * (v[k] - tv);
        filtered_v += (filter.velocity[0][k] - tv) * (filter.velocity[0][k] - tv);
        smoothed_a += (a[k] - ta) * (a[k] - ta);
        filtered_a += (filter.acceleration[0][k] - ta) * (filter.acceleration[0][k] - ta);
    }
    std::cout << filter_id << " " << rate_hz << " Hz q " << q << ": velocity RMSE ratio "
              << "smoother/filter " << std::sqrt(smoothed_v / filtered_v) << ", acceleration "
              << std::sqrt(smoothed_a / filtered_a) << "\n";
    EXPECT_LT(smoothed_v, filtered_v);
    EXPECT_LT(smoothed_a, filtered_a);
}

TEST(KalmanRtsSmoother, BeatsTheCausalFilterOfTheSameModel) {
    for (double rate_hz : {50.0, 1000.0}) {
        expect_smoother_beats_filter<2>("kalman_cv", rate_hz, 1e-4);
        expect_smoother_beats_filter<3>("kalman", rate_hz, 0.01);
        expect_smoother_beats_filter<4>("kalman_cj", rate_hz, 1.0);
    }
}

}  // namespace
}  // namespace estbench::test

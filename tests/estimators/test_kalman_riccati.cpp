// The Kalman family's model and steady state (plugins/kalman_common), on their own: the
// continuous-noise Q against a numerical integral of its definition, and the doubling
// algorithm's Riccati solution against the covariance recursion's limit, for every order.
#include "kalman_common/kalman_model.hpp"
#include "kalman_common/riccati.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>

namespace estbench::kalman {
namespace {

// Q(dt) = integral over s in [0, dt] of F(s) G q_c G' F(s)', G = e_{N-1}: composite Simpson
// with 2000 intervals on the exact F(s) (polynomial integrand of degree 2N-2: Simpson is exact
// up to rounding for N <= 2, and within 1e-13 relative beyond).
template <int N>
Matrix<N> integrated_white_noise(double q_c, double dt) {
    const int intervals = 2000;
    const double h = dt / intervals;
    Matrix<N> sum = Matrix<N>::Zero();
    for (int k = 0; k <= intervals; ++k) {
        const double s = k * h;
        Vector<N> column;  // F(s) e_{N-1}: s^(N-1-i) / (N-1-i)!
        for (int i = 0; i < N; ++i) column[i] = std::pow(s, N - 1 - i) / std::tgamma(N - i);
        const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        sum += weight * column * column.transpose();
    }
    return q_c * sum * h / 3.0;
}

template <int N>
void expect_continuous_q_is_the_integral(double dt) {
    ProcessNoise<N> noise;
    noise.model = NoiseModel::continuous;
    noise.q_c = 3.7;
    const Matrix<N> q = noise.over(dt);
    const Matrix<N> reference = integrated_white_noise<N>(3.7, dt);
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j)
            EXPECT_NEAR(q(i, j), reference(i, j), 1e-11 * std::fabs(reference(i, j)))
                << "N = " << N << ", (" << i << ", " << j << ")";
}

TEST(KalmanModel, ContinuousProcessNoiseIsTheIntegralOfWhiteNoiseOnTheHighestDerivative) {
    for (double dt : {0.02, 0.37, 1.5}) {
        expect_continuous_q_is_the_integral<2>(dt);
        expect_continuous_q_is_the_integral<3>(dt);
        expect_continuous_q_is_the_integral<4>(dt);
    }
}

TEST(KalmanModel, TransitionIsTheMatrixExponentialOfTheChainOfIntegrators) {
    // F(dt) = exp(A dt), A the shift (x_i' = x_{i+1}); A is nilpotent, so the series ends.
    const double dt = 0.3;
    Matrix<4> a = Matrix<4>::Zero();
    for (int i = 0; i < 3; ++i) a(i, i + 1) = 1.0;
    const Matrix<4> ad = a * dt;
    const Matrix<4> exponential =
        Matrix<4>::Identity() + ad + ad * ad / 2.0 + ad * ad * ad / 6.0;
    EXPECT_LT((transition<4>(dt) - exponential).cwiseAbs().maxCoeff(), 1e-15);
    const Matrix<3> f3 = exponential.topLeftCorner<3, 3>();
    const Matrix<2> f2 = exponential.topLeftCorner<2, 2>();
    EXPECT_LT((transition<3>(dt) - f3).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((transition<2>(dt) - f2).cwiseAbs().maxCoeff(), 1e-15);
}

// The limit of the recursion P -> (F P F' + Q) corrected, run until the gain stops moving.
template <int N>
Vector<N> recursion_limit(const Matrix<N>& f, const Matrix<N>& q, double r, Matrix<N>& p) {
    p = Matrix<N>::Identity() * 100.0;
    p(0, 0) = r;
    Vector<N> gain = Vector<N>::Zero(), previous = Vector<N>::Constant(1.0);
    for (long k = 0; k < 2000000 && gain != previous; ++k) {
        previous = gain;
        gain = predict_and_correct<N>(p, f, q, r);
    }
    return gain;
}

struct Case {
    double rate_hz, q, r;
    NoiseModel model;
};

template <int N>
void expect_riccati_equals_recursion_limit(const Case& c) {
    SCOPED_TRACE(::testing::Message() << "N = " << N << ", " << c.rate_hz << " Hz, q = " << c.q
                                      << ", r = " << c.r << ", model "
                                      << static_cast<int>(c.model));
    ProcessNoise<N> noise;
    noise.model = c.model;
    noise.q = c.q;
    noise.q_c = c.q * c.rate_hz;
    noise.nominal_period_s = 1.0 / c.rate_hz;
    const double dt = 1.0 / c.rate_hz;
    const Matrix<N> f = transition<N>(dt), q = noise.over(dt);
    const SteadyState<N> steady = solve_steady_state<N>(f, q, c.r);
    ASSERT_TRUE(steady.converged);
    EXPECT_LE(steady.doubling_steps, 40);
    Matrix<N> p;
    const Vector<N> limit = recursion_limit<N>(f, q, c.r, p);
    for (int i = 0; i < N; ++i) {
        EXPECT_NEAR(steady.gain[i], limit[i], 1e-12 * std::fabs(limit[i])) << "K" << i;
        for (int j = 0; j < N; ++j)
            EXPECT_NEAR(steady.posterior(i, j), p(i, j),
                        1e-12 * std::sqrt(p(i, i) * p(j, j))) << "P" << i << j;
    }
    // The solution satisfies the Riccati equation itself.
    const Matrix<N> x = steady.prior;
    const Vector<N> fx = f * x.col(0);
    const Matrix<N> residual = f * x * f.transpose() - fx * fx.transpose() / (x(0, 0) + c.r) +
                               q - x;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * x.cwiseAbs().maxCoeff());
}

TEST(KalmanRiccati, SteadyStateGainEqualsTheRecursionsLimit) {
    const double paper_r = 0.026 * 0.026 / 3.0;
    for (NoiseModel model : {NoiseModel::per_step, NoiseModel::continuous}) {
        for (const Case& c : {Case{50, 0.01, paper_r, model}, Case{50, 1.0, paper_r, model},
                              Case{1000, 0.01, 1e-6, model}, Case{100, 1e-4, 2.4e-13, model}}) {
            expect_riccati_equals_recursion_limit<3>(c);
        }
        for (const Case& c : {Case{50, 1e-4, paper_r, model}, Case{1000, 1e-3, 1e-6, model},
                              Case{50, 1e-2, 2.4e-13, model}})
            expect_riccati_equals_recursion_limit<2>(c);
        for (const Case& c : {Case{50, 1.0, paper_r, model}, Case{1000, 10.0, 1e-6, model},
                              Case{500, 1e-2, 1e-6, model}})
            expect_riccati_equals_recursion_limit<4>(c);
    }
}

// The paper's filter (estimators.md, checked): K = [0.24215, 1.67591, 5.79933] at 50 Hz.
TEST(KalmanRiccati, PaperSteadyStateGain) {
    ProcessNoise<3> noise;
    const SteadyState<3> steady =
        solve_steady_state<3>(transition<3>(0.02), noise.over(0.02), 0.026 * 0.026 / 3.0);
    EXPECT_NEAR(steady.gain[0], 0.24215, 5e-6);
    EXPECT_NEAR(steady.gain[1], 1.67591, 5e-6);
    EXPECT_NEAR(steady.gain[2], 5.79933, 5e-6);
    EXPECT_NEAR(std::sqrt(steady.posterior(1, 1)), 0.064146, 5e-7);
}

}  // namespace
}  // namespace estbench::kalman

// alpha_beta_gamma plugin, loaded through the host: its gains are the kalman plugin's steady
// state (the reference K at 50 Hz, and the plain Riccati recursion written here for tracking
// indices from 1e-6 to 100); it equals the kalman plugin once that has converged; parabolas are
// tracked exactly over irregular steps and gaps; errors vanish on a sine as the noise does.
#include "estimators/causal_test_support.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

namespace estbench::test {
namespace {

constexpr const char* kId = "alpha_beta_gamma";
constexpr double kPaperBound_rad = 0.026;

TEST(AlphaBetaGammaPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    expect_declared_parameters(info, {{"q_c", "(rad/s^3)^2/Hz", 0.5, 0.0, 1e15},
                                      {"tracking_index", "", 0.0, 0.0, 1e6},
                                      {"r", "rad^2", 0.0, 0.0, 1e6}});
}

// The state change caused by a unit impulse after zeros: the gain vector K in physical units.
Eigen::Vector3d impulse_gain(const RunOptions& options, double period_s) {
    const std::size_t n = 20;
    Signal s = sample_signal(regular_times(n, period_s, 0.0), [](double) { return 0.0; });
    s.position_rad[0][n - 1] = 1.0;
    const Trace out = run_plugin(kId, s, options);
    return {out.position[0][n - 1], out.velocity[0][n - 1], out.acceleration[0][n - 1]};
}

// At 50 Hz with q_c = 0.5 (q = 0.01 per step) and d = 0.026: the kalman plugin's checked
// steady-state gain K = [0.24215, 1.67591, 5.79933], from the first sample on.
TEST(AlphaBetaGammaPlugin, GainIsTheKalmanSteadyStateOfThePaper) {
    const Eigen::Vector3d k = impulse_gain(with_bound(kPaperBound_rad), 0.02);
    EXPECT_NEAR(k[0], 0.24215, 5e-6);
    EXPECT_NEAR(k[1], 1.67591, 5e-6);
    EXPECT_NEAR(k[2], 5.79933, 5e-6);
}

// The plain Riccati recursion in the scaled model (T = 1, R = 1, Q = diag(0, 0, Lambda^2)),
// iterated to convergence in long double (in double, the rounding of P = P- - K H P- leaves
// 2e-9 of relative error at Lambda = 1e-6): K = [alpha, beta, gamma/2].
Eigen::Vector3d riccati_gain(double tracking_index) {
    using Matrix = Eigen::Matrix<long double, 3, 3>;
    using Vector = Eigen::Matrix<long double, 3, 1>;
    Matrix f;
    f << 1, 1, 0.5, 0, 1, 1, 0, 0, 1;
    Matrix p = Matrix::Identity() * 1e3L;
    Vector gain = Vector::Zero();
    for (int i = 0; i < 2000000; ++i) {
        Matrix prior = f * p * f.transpose();
        prior(2, 2) += static_cast<long double>(tracking_index) * tracking_index;
        const Vector next = prior.col(0) / (prior(0, 0) + 1.0L);
        p = prior - next * prior.row(0);
        const bool settled = ((next - gain).array().abs() <= 1e-19L * next.array().abs()).all();
        gain = next;
        if (settled) break;
    }
    return gain.cast<double>();
}

TEST(AlphaBetaGammaPlugin, GainsEqualThePlainRiccatiRecursionOverTrackingIndices) {
    for (double index : {1e-6, 1e-3, 0.1, 1.0, 100.0}) {
        RunOptions options;
        options.settings = {{"tracking_index", index}};
        const double period_s = 0.01;
        const Eigen::Vector3d k = impulse_gain(options, period_s);
        const Eigen::Vector3d reference = riccati_gain(index);
        EXPECT_NEAR(k[0], reference[0], 1e-9 * reference[0]) << index;
        EXPECT_NEAR(k[1] * period_s, reference[1], 1e-8 * reference[1]) << index;
        EXPECT_NEAR(k[2] * period_s * period_s, reference[2], 1e-7 * reference[2]) << index;
    }
}

// Same filter as the kalman plugin (q = q_c T) once the Kalman gain has converged.
TEST(AlphaBetaGammaPlugin, EqualsTheKalmanPluginAtSteadyState) {
    const Sine sine;
    const Signal s = noisy_sine(sine, regular_times(3000, 0.02, 0.0), kPaperBound_rad, 3);
    const Trace abg = run_plugin(kId, s, with_bound(kPaperBound_rad));
    const Trace kf = run_plugin("kalman", s, with_bound(kPaperBound_rad, {{"q", 0.01}}));
    for (std::size_t k = 1500; k < s.samples(); ++k) {
        ASSERT_NEAR(abg.position[0][k], kf.position[0][k], 1e-9) << k;
        ASSERT_NEAR(abg.velocity[0][k], kf.velocity[0][k], 1e-8) << k;
        ASSERT_NEAR(abg.acceleration[0][k], kf.acceleration[0][k], 1e-7) << k;
    }
}

// A parabola is a noise-free trajectory of the model: after the start-up error decays it is
// tracked exactly, over +-40 % jitter and gaps (gains applied in each step's own time unit).
TEST(AlphaBetaGammaPlugin, TracksParabolasExactlyOverIrregularStepsAndGaps) {
    const Signal full = sample_signal(jittered_times(2500, 0.4, 11), parabola);
    const Signal s = drop_samples(full, {300, 301, 302, 303, 700, 1100, 1101, 1800, 1801, 1802});
    const Trace out = run_plugin(kId, s, with_bound(kPaperBound_rad));
    for (std::size_t k = 1500; k < s.samples(); ++k) {
        const double t = s.time_s[k];
        ASSERT_NEAR(out.position[0][k], parabola(t), 1e-10) << k;
        ASSERT_NEAR(out.velocity[0][k], 0.9 - 0.7 * t, 1e-9) << k;
        ASSERT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << k;
    }
}

// R from the sensor follows the noise: as d -> 0 the filter tightens and the errors vanish.
TEST(AlphaBetaGammaPlugin, ConvergesOnASineAsTheNoiseVanishes) {
    const Sine sine;
    const std::vector<double> times = regular_times(20000, 1e-3, 0.0);
    double previous_velocity = 1e9, previous_acceleration = 1e9, first_velocity = 0.0;
    for (double bound : {1e-2, 1e-3, 1e-4, 1e-5}) {
        const Signal s = noisy_sine(sine, times, bound, 7);
        const Trace out = run_plugin(kId, s, with_bound(bound, {{"q_c", 50.0}}));
        const double velocity = rms_error(out.velocity[0], s.time_s,
                                          [&](double t) { return sine.velocity(t); }, 5000);
        const double acceleration = rms_error(out.acceleration[0], s.time_s,
                                              [&](double t) { return sine.acceleration(t); }, 5000);
        EXPECT_LT(velocity, 0.5 * previous_velocity) << bound;
        EXPECT_LT(acceleration, 0.85 * previous_acceleration) << bound;
        if (bound == 1e-2) first_velocity = velocity;
        previous_velocity = velocity;
        previous_acceleration = acceleration;
    }
    EXPECT_LT(previous_velocity, 0.05 * first_velocity);
}

TEST(AlphaBetaGammaPlugin, MeasurementVarianceFromSensorOrParameter) {
    // Lambda from q_c, R = d^2/3 + s^2/12 equals the same Lambda given directly.
    RunOptions sensor = with_bound(0.01);
    sensor.sensor.quantization_step_rad = 0.004;
    const double period_s = 0.001, r = 0.01 * 0.01 / 3.0 + 0.004 * 0.004 / 12.0;
    const double index = std::sqrt(0.5 * period_s / r) * period_s * period_s;
    RunOptions direct;
    direct.settings = {{"tracking_index", index}};
    const Eigen::Vector3d a = impulse_gain(sensor, period_s), b = impulse_gain(direct, period_s);
    EXPECT_NEAR(a[0], b[0], 1e-12);
    RunOptions set_r;
    set_r.settings = {{"r", r}};
    EXPECT_NEAR(impulse_gain(set_r, period_s)[0], b[0], 1e-12);
    // ABI 1.1: a sensor that gives the noise's standard deviation sets R = sigma^2 + s^2/12,
    // whatever its bound says (a Gaussian sensor's bound is 3 sigma, not sqrt(3) sigma).
    RunOptions gaussian = with_bound(0.03);
    gaussian.sensor.noise_kind = ESTBENCH_NOISE_GAUSSIAN;
    gaussian.sensor.noise_std_rad = 0.01;
    RunOptions gaussian_r;
    gaussian_r.settings = {{"r", 1e-4}};
    EXPECT_NEAR(impulse_gain(gaussian, period_s)[0], impulse_gain(gaussian_r, period_s)[0], 1e-12);
    const Signal s = sample_signal(regular_times(3), parabola);
    expect_plugin_error(kId, s, RunOptions{}, "no measurement variance");
    expect_plugin_error(kId, s, with_bound(0.0), "R would be 0");
}

TEST(AlphaBetaGammaPlugin, RejectsBadSamples) { expect_rejects_bad_samples(kId, with_bound(0.026)); }

}  // namespace
}  // namespace estbench::test

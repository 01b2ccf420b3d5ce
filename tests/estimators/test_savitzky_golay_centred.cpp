// savitzky_golay_centred plugin (an ABI 1.1 whole-log estimator), loaded through the host:
// exact on polynomials of its order for regular, irregular and gapped times (ends included),
// and equal to a direct least-squares solve written here (Householder QR on unscaled times).
#include "estimators/plugin_runner.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

namespace estbench::test {
namespace {

constexpr const char* kId = "savitzky_golay_centred";

// A cubic with exact derivatives (rad, rad/s, rad/s^2).
double cubic(double t) { return 0.4 - 1.1 * t + 0.8 * t * t - 0.3 * t * t * t; }
double cubic_velocity(double t) { return -1.1 + 1.6 * t - 0.9 * t * t; }
double cubic_acceleration(double t) { return 1.6 - 1.8 * t; }

RunOptions window(double window_s, double order) {
    RunOptions options;
    options.settings = {{"window_s", window_s}, {"order", order}};
    return options;
}

TEST(SavitzkyGolayCentred, DeclaresANonCausalLogEstimatorWithTuningRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_FALSE(info.is_causal);
    EXPECT_TRUE(info.is_log_estimator);
    EXPECT_FALSE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 0u);
    EXPECT_EQ(info.warmup_s, 0.0);
    expect_declared_parameters(info, {{"window_s", "s", 0.2, 1e-6, 100.0},
                                      {"order", "", 2.0, 2.0, 3.0}});
    ASSERT_TRUE(info.declares_tuning);
    EXPECT_EQ(find_parameter(info, "window_s")->tuning.scale, ESTBENCH_TUNING_LOG);
    EXPECT_EQ(find_parameter(info, "window_s")->tuning.low, 0.02);
    EXPECT_EQ(find_parameter(info, "window_s")->tuning.high, 2.0);
    EXPECT_EQ(find_parameter(info, "order")->tuning.scale, ESTBENCH_TUNING_INTEGER);
}

TEST(SavitzkyGolayCentred, Order2IsExactOnAParabolaAtEverySampleEndsIncluded) {
    const Signal s = sample_signal(regular_times(120), parabola);
    const Trace out = run_plugin(kId, s, window(0.1, 2));
    for (std::size_t k = 0; k < s.samples(); ++k) {
        EXPECT_NEAR(out.position[0][k], parabola(s.time_s[k]), 1e-12) << "k = " << k;
        EXPECT_NEAR(out.velocity[0][k], 0.9 - 0.7 * s.time_s[k], 1e-10) << "k = " << k;
        EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << "k = " << k;
    }
}

TEST(SavitzkyGolayCentred, Order3IsExactOnACubicWithIrregularSteps) {
    const Signal s = sample_signal(jittered_times(300, 0.45, 11), cubic);
    const Trace out = run_plugin(kId, s, window(0.12, 3));
    for (std::size_t k = 0; k < s.samples(); ++k) {
        const double t = s.time_s[k];
        EXPECT_NEAR(out.position[0][k], cubic(t), 1e-11) << "k = " << k;
        EXPECT_NEAR(out.velocity[0][k], cubic_velocity(t), 1e-9) << "k = " << k;
        EXPECT_NEAR(out.acceleration[0][k], cubic_acceleration(t), 1e-6) << "k = " << k;
    }
}

TEST(SavitzkyGolayCentred, Order2IsNotExactOnACubic) {
    // The test above could not fail if the order were ignored: order 2 must miss a cubic.
    const Signal s = sample_signal(regular_times(200), cubic);
    const Trace out = run_plugin(kId, s, window(0.3, 2));
    double worst = 0.0;
    for (std::size_t k = 0; k < s.samples(); ++k)
        worst = std::max(worst, std::abs(out.velocity[0][k] - cubic_velocity(s.time_s[k])));
    EXPECT_GT(worst, 1e-4);
}

TEST(SavitzkyGolayCentred, GapsAreOnlyFewerSamplesInTheWindow) {
    // Gaps of 3 samples and one of 20 samples (0.27 s, wider than the 0.1 s window: the
    // window is widened to the nearest order + 1 samples there).
    std::vector<std::size_t> dropped = {10, 11, 12, 40};
    for (std::size_t k = 60; k < 80; ++k) dropped.push_back(k);
    const Signal s = drop_samples(sample_signal(regular_times(150), cubic), dropped);
    for (double order : {2.0, 3.0}) {
        const Trace out = run_plugin(kId, s, window(0.1, order));
        for (std::size_t k = 0; k < s.samples(); ++k) {
            const double t = s.time_s[k];
            if (order == 3.0) {
                EXPECT_NEAR(out.velocity[0][k], cubic_velocity(t), 1e-8) << "k = " << k;
                EXPECT_NEAR(out.acceleration[0][k], cubic_acceleration(t), 1e-5) << "k = " << k;
            }
            EXPECT_TRUE(std::isfinite(out.velocity[0][k])) << "k = " << k;
        }
    }
    const Signal p = drop_samples(sample_signal(regular_times(150), parabola), dropped);
    const Trace out = run_plugin(kId, p, window(0.1, 2));
    for (std::size_t k = 0; k < p.samples(); ++k)
        EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-7) << "k = " << k;
}

// The independent formulation: for every sample, the samples within w/2 (at least order + 1,
// nearest first), a Vandermonde matrix on the unscaled offsets t_k - t_i, and Eigen's
// Householder QR least-squares solve.
struct Direct {
    double position, velocity, acceleration;
};

Direct direct_fit(const std::vector<double>& t, const std::vector<double>& y, std::size_t i,
                  double window_s, int order) {
    std::vector<std::size_t> used;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (std::abs(t[k] - t[i]) <= window_s / 2) used.push_back(k);
    EXPECT_GE(used.size(), static_cast<std::size_t>(order + 1)) << "the test's windows are full";
    Eigen::MatrixXd a(used.size(), order + 1);
    Eigen::VectorXd b(used.size());
    for (std::size_t r = 0; r < used.size(); ++r) {
        const double tau = t[used[r]] - t[i];
        for (int m = 0; m <= order; ++m) a(r, m) = std::pow(tau, m);
        b(r) = y[used[r]];
    }
    const Eigen::VectorXd c = a.householderQr().solve(b);
    return {c(0), c(1), 2.0 * c(2)};
}

TEST(SavitzkyGolayCentred, MatchesADirectQrSolveOnNoisyIrregularSamplesOfTwoJoints) {
    Signal s = sample_signal(jittered_times(400, 0.3, 5, 0.001, 0.0),
                             [](double t) { return std::sin(7.0 * t) + 0.2 * t; });
    UniformNoise noise(0.01, 3);
    for (double& y : s.position_rad[0]) y += noise();
    s.position_rad.push_back(s.position_rad[0]);
    for (double& y : s.position_rad[1]) y = 0.5 - y;  // a second, different joint
    for (int order : {2, 3}) {
        const double w = 0.0371;  // about 37 samples; a boundary is never within rounding
        const Trace out = run_plugin(kId, s, window(w, order));
        for (std::size_t j = 0; j < 2; ++j)
            for (std::size_t k = 0; k < s.samples(); ++k) {
                const Direct d = direct_fit(s.time_s, s.position_rad[j], k, w, order);
                EXPECT_NEAR(out.position[j][k], d.position, 1e-10) << "joint " << j << " k " << k;
                EXPECT_NEAR(out.velocity[j][k], d.velocity, 1e-7 * (1 + std::abs(d.velocity)))
                    << "joint " << j << " k " << k;
                EXPECT_NEAR(out.acceleration[j][k], d.acceleration,
                            1e-5 * (1 + std::abs(d.acceleration)))
                    << "joint " << j << " k " << k;
            }
    }
}

TEST(SavitzkyGolayCentred, ALogOfTwoSamplesGivesTheSecantAndZeroAcceleration) {
    const Signal s = sample_signal({0.5, 0.75}, parabola);
    const Trace out = run_plugin(kId, s, window(0.1, 3));
    const double secant = (parabola(0.75) - parabola(0.5)) / 0.25;
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_NEAR(out.velocity[0][k], secant, 1e-12);
        EXPECT_EQ(out.acceleration[0][k], 0.0);
    }
}

TEST(SavitzkyGolayCentred, RefusesAnOrderThatIsNotAnInteger) {
    const Signal s = sample_signal(regular_times(10), parabola);
    try {
        run_plugin(kId, s, window(0.1, 2.5));
        FAIL() << "order 2.5 was accepted";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("order must be 2 or 3"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace estbench::test

// savitzky_golay plugin, loaded through the host: exact on polynomials of its order once p + 1
// samples exist (regular, jittered and gapped times), equal to a direct least-squares solve
// (Householder QR of the Vandermonde matrix, written here) on noisy data at every sample, also
// after a million running-sum updates at large absolute times; convergence on a sine as the
// noise and the window shrink; parameters and bad input.
#include "estimators/causal_test_support.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

namespace estbench::test {
namespace {

constexpr const char* kId = "savitzky_golay";

RunOptions fit(double window_s, int order, double nominal_period_s = 0.0) {
    RunOptions options;
    options.settings = {{"window_s", window_s}, {"order", order}};
    options.nominal_period_s = nominal_period_s;
    return options;
}

TEST(SavitzkyGolayPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 4u);
    expect_declared_parameters(info, {{"window_s", "s", 0.4, 1e-6, 1e3}, {"order", "", 2.0, 2.0, 3.0}});
}

double cubic(double t) { return 0.3 - 0.8 * t + 0.45 * t * t + 0.12 * t * t * t; }
double cubic_velocity(double t) { return -0.8 + 0.9 * t + 0.36 * t * t; }
double cubic_acceleration(double t) { return 0.9 + 0.72 * t; }

// Order p reproduces a degree-p polynomial and its derivatives at every sample from the
// (p + 1)-th on, whatever the steps: regular, jittered by +-40 %, and with gaps longer than
// the window (where the fit reaches back to the p + 1 newest samples).
TEST(SavitzkyGolayPlugin, ExactOnPolynomialsOfItsOrder) {
    const std::vector<Signal> signals_2 = {
        sample_signal(regular_times(400), parabola),
        drop_samples(sample_signal(jittered_times(400, 0.4, 3), parabola),
                     {50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 200, 300, 301})};
    for (const Signal& s : signals_2)
        for (double window_s : {0.05, 0.15}) {
            const Trace out = run_plugin(kId, s, fit(window_s, 2, kOddPeriod_s));
            for (std::size_t k = 2; k < s.samples(); ++k) {
                const double t = s.time_s[k];
                ASSERT_NEAR(out.position[0][k], parabola(t), 1e-12) << k;
                ASSERT_NEAR(out.velocity[0][k], 0.9 - 0.7 * t, 1e-10) << k;
                ASSERT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << k;
            }
        }
    const Signal cubic_gaps = drop_samples(sample_signal(jittered_times(400, 0.4, 4), cubic),
                                           {40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 250});
    for (double window_s : {0.06, 0.2}) {
        const Trace out = run_plugin(kId, cubic_gaps, fit(window_s, 3, kOddPeriod_s));
        for (std::size_t k = 3; k < cubic_gaps.samples(); ++k) {
            const double t = cubic_gaps.time_s[k];
            ASSERT_NEAR(out.position[0][k], cubic(t), 1e-11) << k;
            ASSERT_NEAR(out.velocity[0][k], cubic_velocity(t), 1e-8) << k;
            ASSERT_NEAR(out.acceleration[0][k], cubic_acceleration(t), 1e-6) << k;
        }
    }
}

// The reference: at each sample, the samples with t_k - t_j <= W (+ 1e-6 T), or the p + 1
// newest when fewer (all when fewer exist), fitted by least squares with Householder QR of the
// Vandermonde matrix in tau = (t_j - t_k) / W; value, slope and curvature at tau = 0.
struct Direct {
    std::vector<double> position, velocity, acceleration;
};

Direct direct_fit(const Signal& s, std::size_t joint, double window_s, int order, double period_s) {
    Direct out;
    const std::size_t coefficients = static_cast<std::size_t>(order) + 1;
    for (std::size_t k = 0; k < s.samples(); ++k) {
        std::size_t first = k;
        while (first > 0 && s.time_s[k] - s.time_s[first - 1] <= window_s + 1e-6 * period_s) --first;
        if (k + 1 - first < coefficients) first = k + 1 >= coefficients ? k + 1 - coefficients : 0;
        const std::size_t n = k + 1 - first, degree = std::min(n, coefficients) - 1;
        Eigen::MatrixXd v(n, degree + 1);
        Eigen::VectorXd y(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double tau = (s.time_s[first + i] - s.time_s[k]) / window_s;
            for (std::size_t a = 0; a <= degree; ++a) v(i, a) = std::pow(tau, static_cast<double>(a));
            y[i] = s.position_rad[joint][first + i];
        }
        const Eigen::VectorXd c = v.householderQr().solve(y);
        out.position.push_back(c[0]);
        out.velocity.push_back(degree >= 1 ? c[1] / window_s : 0.0);
        out.acceleration.push_back(degree >= 2 ? 2.0 * c[2] / (window_s * window_s) : 0.0);
    }
    return out;
}

void expect_matches_direct_fit(const Signal& s, double window_s, int order, double period_s,
                               std::size_t from = 0) {
    const Trace out = run_plugin(kId, s, fit(window_s, order, period_s));
    for (std::size_t c = 0; c < s.joints(); ++c) {
        const Direct ref = direct_fit(s, c, window_s, order, period_s);
        for (std::size_t k = from; k < s.samples(); ++k) {
            ASSERT_NEAR(out.position[c][k], ref.position[k], 1e-10) << "joint " << c << " k " << k;
            ASSERT_NEAR(out.velocity[c][k], ref.velocity[k], 1e-8 * (1 + std::fabs(ref.velocity[k])))
                << "joint " << c << " k " << k;
            ASSERT_NEAR(out.acceleration[c][k], ref.acceleration[k],
                        1e-6 * (1 + std::fabs(ref.acceleration[k])))
                << "joint " << c << " k " << k;
        }
    }
}

TEST(SavitzkyGolayPlugin, EqualsADirectLeastSquaresSolveOnNoisyIrregularData) {
    const Sine sine;
    const Signal jittered = noisy_sine(sine, jittered_times(1500, 0.5, 8), 0.026, 21);
    const Signal gapped = drop_samples(jittered, {100, 101, 102, 103, 104, 105, 106, 107, 108, 109,
                                                  110, 111, 112, 113, 114, 115, 116, 500, 900, 901});
    Signal two = gapped;
    UniformNoise noise(0.01, 5);
    two.position_rad.push_back({});
    for (double t : two.time_s) two.position_rad[1].push_back(cubic(t) + noise());
    for (int order : {2, 3})
        for (double window_s : {0.05, 0.2, 0.6}) expect_matches_direct_fit(two, window_s, order, kOddPeriod_s);
}

// Numerical safety of the running sums: one million samples at 10 kHz starting at t = 10^4 s,
// positions near 100 rad; the last thousand estimates still equal the direct solve.
TEST(SavitzkyGolayPlugin, RunningSumsStayExactOverAMillionSamplesAtLargeTimes) {
    const Sine sine{2.0, 0.1};
    std::vector<double> times = regular_times(1000000, 1e-4, 1e4);
    UniformNoise noise(0.026, 9);
    Signal s = sample_signal(times, [&](double t) { return 100.0 + sine.position(t) + noise(); });
    const Trace out = run_plugin(kId, s, fit(0.05, 3, 1e-4));
    Signal tail;
    const std::size_t keep = 1600;
    tail.time_s.assign(times.end() - keep, times.end());
    tail.position_rad = {std::vector<double>(s.position_rad[0].end() - keep, s.position_rad[0].end())};
    const Direct ref = direct_fit(tail, 0, 0.05, 3, 1e-4);
    for (std::size_t i = keep - 1000; i < keep; ++i) {
        const std::size_t k = s.samples() - keep + i;
        ASSERT_NEAR(out.position[0][k], ref.position[i], 1e-9) << k;
        ASSERT_NEAR(out.velocity[0][k], ref.velocity[i], 1e-6) << k;
        ASSERT_NEAR(out.acceleration[0][k], ref.acceleration[i], 1e-3) << k;
    }
}

// As the noise goes to 0 with the window shrunk with it (W ~ d^(1/5), the order of the
// bias-variance balance of a quadratic fit), the velocity and acceleration errors go to 0.
TEST(SavitzkyGolayPlugin, ConvergesOnASineAsTheNoiseVanishes) {
    const Sine sine;
    const std::vector<double> times = regular_times(20000, 1e-3, 0.0);
    double previous_velocity = 1e9, previous_acceleration = 1e9, first_velocity = 0.0;
    for (double bound : {1e-2, 1e-4, 1e-6, 1e-8}) {
        const double window_s = 0.5 * std::pow(bound / 1e-2, 0.2);
        const Signal s = noisy_sine(sine, times, bound, 17);
        const Trace out = run_plugin(kId, s, fit(window_s, 2));
        const std::size_t from = 1000;
        const double velocity = rms_error(out.velocity[0], s.time_s,
                                          [&](double t) { return sine.velocity(t); }, from);
        const double acceleration = rms_error(out.acceleration[0], s.time_s,
                                              [&](double t) { return sine.acceleration(t); }, from);
        EXPECT_LT(velocity, 0.5 * previous_velocity) << bound;
        EXPECT_LT(acceleration, 0.7 * previous_acceleration) << bound;
        if (bound == 1e-2) first_velocity = velocity;
        previous_velocity = velocity;
        previous_acceleration = acceleration;
    }
    EXPECT_LT(previous_velocity, 0.01 * first_velocity);
}

TEST(SavitzkyGolayPlugin, StartUpUsesTheSamplesThereAre) {
    const Signal s = sample_signal({0.0, 0.5, 1.0, 1.5}, [](double t) { return 1.0 + 2.0 * t; });
    const Trace out = run_plugin(kId, s, fit(10.0, 3));
    EXPECT_EQ(out.position[0][0], 1.0);
    EXPECT_EQ(out.velocity[0][0], 0.0);
    EXPECT_NEAR(out.velocity[0][1], 2.0, 1e-13);
    EXPECT_EQ(out.acceleration[0][1], 0.0);
    EXPECT_NEAR(out.acceleration[0][2], 0.0, 1e-12);
    EXPECT_NEAR(out.velocity[0][3], 2.0, 1e-12);
}

TEST(SavitzkyGolayPlugin, RejectsBadOrderAndBadSamples) {
    const Signal s = sample_signal(regular_times(3), parabola);
    RunOptions half_order = fit(0.1, 2);
    half_order.settings["order"] = 2.5;
    expect_plugin_error(kId, s, half_order, "order must be 2 or 3");
    expect_rejects_bad_samples(kId, fit(0.1, 2));
}

}  // namespace
}  // namespace estbench::test

// butterworth_difference plugin, loaded through the host: on regular steps it equals the textbook
// pre-warped bilinear Butterworth biquad (written here from its coefficients) followed by
// backward differences; -3 dB at the cutoff; ramps exact in steady state over irregular steps
// and gaps; errors vanish on a sine as the noise does (cutoff raised with it); bad input.
#include "estimators/causal_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace estbench::test {
namespace {

constexpr const char* kId = "butterworth_difference";

RunOptions cutoff(double hz, double nominal_period_s = 0.0) {
    RunOptions options;
    options.settings = {{"cutoff_hz", hz}};
    options.nominal_period_s = nominal_period_s;
    return options;
}

TEST(ButterworthDifferencePlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    expect_declared_parameters(info, {{"cutoff_hz", "Hz", 3.0, 1e-6, 1e9}});
}

// y_k = b0 x_k + b1 x_{k-1} + b2 x_{k-2} - a1 y_{k-1} - a2 y_{k-2} with K = tan(pi f_c T):
// b0 = K^2 / D, b1 = 2 b0, b2 = b0, a1 = 2 (K^2 - 1) / D, a2 = (1 - sqrt2 K + K^2) / D,
// D = 1 + sqrt2 K + K^2; history at rest on the first sample.
std::vector<double> textbook_biquad(const std::vector<double>& x, double cutoff_hz, double period_s) {
    const double k = std::tan(std::numbers::pi * cutoff_hz * period_s), r2 = std::numbers::sqrt2;
    const double d = 1.0 + r2 * k + k * k;
    const double b0 = k * k / d, b1 = 2.0 * b0, b2 = b0;
    const double a1 = 2.0 * (k * k - 1.0) / d, a2 = (1.0 - r2 * k + k * k) / d;
    std::vector<double> y(x.size());
    double x1 = x[0], x2 = x[0], y1 = x[0], y2 = x[0];
    for (std::size_t i = 0; i < x.size(); ++i) {
        y[i] = b0 * x[i] + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1;
        x1 = x[i];
        y2 = y1;
        y1 = y[i];
    }
    return y;
}

TEST(ButterworthDifferencePlugin, EqualsTheTextbookBiquadAndBackwardDifferences) {
    for (double rate_hz : {50.0, 1000.0, 10000.0})
        for (double hz : {0.5, 5.0, 20.0}) {
            const double period_s = 1.0 / rate_hz;
            const Signal s = noisy_sine(Sine{}, regular_times(3000, period_s, 0.1), 0.026, 4);
            const Trace out = run_plugin(kId, s, cutoff(hz));
            const std::vector<double> y = textbook_biquad(s.position_rad[0], hz, period_s);
            for (std::size_t k = 0; k < s.samples(); ++k) {
                ASSERT_NEAR(out.position[0][k], y[k], 1e-9) << rate_hz << " " << hz << " " << k;
                if (k < 1) continue;
                const double h1 = s.time_s[k] - s.time_s[k - 1];
                const double v = (y[k] - y[k - 1]) / h1;
                ASSERT_NEAR(out.velocity[0][k], v, 1e-9 / period_s) << k;
                if (k < 2) continue;
                const double h2 = s.time_s[k - 1] - s.time_s[k - 2];
                const double a = 2.0 * (v - (y[k - 1] - y[k - 2]) / h2) / (h1 + h2);
                ASSERT_NEAR(out.acceleration[0][k], a, 1e-8 / (period_s * period_s)) << k;
            }
        }
}

// Pre-warping puts the -3 dB point exactly at the cutoff, at the nominal rate: the amplitude
// of the steady output (least-squares sine and cosine over 400 whole periods) is 1/sqrt(2).
TEST(ButterworthDifferencePlugin, GainIsMinus3dBAtTheCutoff) {
    const double rate_hz = 200.0, hz = 40.0;  // 5 samples per period: far from analog behaviour
    const double omega = 2 * std::numbers::pi * hz;
    const Signal s = sample_signal(regular_times(4000, 1.0 / rate_hz, 0.0),
                                   [&](double t) { return std::sin(omega * t); });
    const Trace out = run_plugin(kId, s, cutoff(hz));
    double in_phase = 0.0, quadrature = 0.0;
    const std::size_t from = 2000;
    for (std::size_t k = from; k < s.samples(); ++k) {
        in_phase += out.position[0][k] * std::sin(omega * s.time_s[k]);
        quadrature += out.position[0][k] * std::cos(omega * s.time_s[k]);
    }
    const double n = static_cast<double>(s.samples() - from);
    EXPECT_NEAR(2.0 / n * std::hypot(in_phase, quadrature), 1.0 / std::numbers::sqrt2, 1e-9);
}

// A ramp's filtered signal is the ramp minus a constant lag once the start-up has decayed, for
// any steps (the trapezoidal rule is exact on linear states): velocity exact, acceleration 0.
TEST(ButterworthDifferencePlugin, RampsAreDifferentiatedExactlyOverIrregularStepsAndGaps) {
    const Signal full = sample_signal(jittered_times(3000, 0.4, 6), ramp);
    const Signal s = drop_samples(full, {1000, 1001, 1002, 1003, 2000, 2500, 2501});
    const Trace out = run_plugin(kId, s, cutoff(5.0, kOddPeriod_s));
    for (std::size_t k = 600; k < s.samples(); ++k) {
        ASSERT_NEAR(out.velocity[0][k], 1.3, 1e-9) << k;
        ASSERT_NEAR(out.acceleration[0][k], 0.0, 1e-6) << k;
    }
}

// As the noise goes to 0 the cutoff can rise (here f_c ~ d^(-1/3)), and the errors vanish.
TEST(ButterworthDifferencePlugin, ConvergesOnASineAsTheNoiseVanishes) {
    const Sine sine;
    const std::vector<double> times = regular_times(20000, 1e-3, 0.0);
    double previous_velocity = 1e9, first_velocity = 0.0;
    for (double bound : {1e-2, 1e-4, 1e-6}) {
        const Signal s = noisy_sine(sine, times, bound, 5);
        const double hz = 2.0 * std::pow(1e-2 / bound, 1.0 / 3.0);
        const Trace out = run_plugin(kId, s, cutoff(hz));
        const double velocity = rms_error(out.velocity[0], s.time_s,
                                          [&](double t) { return sine.velocity(t); }, 3000);
        EXPECT_LT(velocity, 0.5 * previous_velocity) << bound;
        if (bound == 1e-2) first_velocity = velocity;
        previous_velocity = velocity;
    }
    EXPECT_LT(previous_velocity, 0.05 * first_velocity);
}

TEST(ButterworthDifferencePlugin, RefusesACutoffAtOrAboveNyquistAndBadSamples) {
    const Signal s = sample_signal(regular_times(3, 0.02, 0.0), ramp);
    expect_plugin_error(kId, s, cutoff(25.0), "Nyquist");
    expect_rejects_bad_samples(kId, cutoff(5.0));
}

}  // namespace
}  // namespace estbench::test

// kalman_adaptive (the likelihood-weighted bank over the white-jerk density), through the
// host: exact on parabolas (every model of the bank is), weights that pick the true density
// on data drawn from one model, consistent variances there (NEES near 1), gaps and irregular
// steps, a coarse encoder at 10 kHz (the staircase-correlated quantization error, issue 25),
// and bad parameters.
#include "estimators/kalman_family_checks.hpp"
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <random>

namespace estbench::test {
namespace {

constexpr const char* kId = "kalman_adaptive";

TEST(KalmanAdaptivePlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_TRUE(info.reports_variance);
    expect_declared_parameters(info, {
        {"q_c_min", "(rad/s^3)^2/Hz", 1e-2, 1e-12, 1e15},
        {"q_c_max", "(rad/s^3)^2/Hz", 1e10, 1e-12, 1e15},
        {"models", "", 7.0, 2.0, 25.0},
        {"memory_s", "s", 0.5, 1e-6, 1e6},
        {"r", "rad^2", 0.0, 0.0, 1e6},
        {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6},
        {"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9},
    });
}

TEST(KalmanAdaptivePlugin, TracksParabolasExactlyOverIrregularStepsAndGaps) {
    const Signal regular = sample_signal(regular_times(3000), parabola);
    const Signal gaps = drop_samples(sample_signal(jittered_times(3000, 0.4, 11), parabola),
                                     {300, 301, 302, 700, 1100, 1101});
    // The paper's sensor, and a noise-free encoder declaring a 1 rad step (the signal itself is
    // not rounded): its likelihood is scored on blocks of step / |v| (the speed reaches
    // 23-28 rad/s in the scored samples: blocks of 1-5 samples, and longer ones before), which
    // must keep every model, and so the mixture, exact as well.
    RunOptions encoder;
    encoder.sensor.quantization_step_rad = 1.0;
    encoder.sensor.noise_kind = ESTBENCH_NOISE_NONE;
    encoder.sensor.noise_std_rad = 0.0;
    for (const RunOptions& options : {with_bound(0.026), encoder})
        for (const Signal* s : {&regular, &gaps}) {
            const Trace out = run_plugin(kId, *s, options);
            for (std::size_t k = 2500; k < s->samples(); ++k) {
                EXPECT_NEAR(out.velocity[0][k], 0.9 - 0.7 * s->time_s[k], 1e-8) << "k = " << k;
                EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-6) << "k = " << k;
            }
        }
}

// Data from the white-jerk model with q_c = 100 (a grid point of the default bank: 1e-2 ..
// 1e10 every 2 decades): the adaptive filter is as precise as the filter told the true q_c,
// within 5 %, and its variances are consistent.
TEST(KalmanAdaptivePlugin, MatchesTheFilterWithTheTrueNoiseOnDataFromTheModel) {
    const double period = 0.01, q_c = 100.0, r = 1e-6;
    const ModelData data = draw_from_model(3, 6, 8000, period, q_c * period, r, 31);
    RunOptions adaptive;
    adaptive.settings = {{"r", r}};
    const Trace out = run_plugin(kId, data.measured, adaptive);
    RunOptions told;
    told.settings = {{"r", r}, {"q", q_c * period}};
    const Trace oracle = run_plugin("kalman", data.measured, told);
    auto velocity_rmse = [&](const Trace& t) {
        double sum = 0.0;
        std::size_t count = 0;
        for (std::size_t c = 0; c < 6; ++c)
            for (std::size_t k = 500; k < 8000; ++k) {
                const double e = t.velocity[c][k] - data.velocity[c][k];
                sum += e * e;
                ++count;
            }
        return std::sqrt(sum / static_cast<double>(count));
    };
    const double adaptive_rmse = velocity_rmse(out), oracle_rmse = velocity_rmse(oracle);
    const double v = nees(out.velocity, data.velocity, out.velocity_variance, 500);
    const double a = nees(out.acceleration, data.acceleration, out.acceleration_variance, 500);
    std::cout << "velocity RMSE adaptive " << adaptive_rmse << ", told the true q "
              << oracle_rmse << "; NEES velocity " << v << ", acceleration " << a << "\n";
    EXPECT_LT(adaptive_rmse, 1.05 * oracle_rmse);
    EXPECT_GT(v, 0.8);
    EXPECT_LT(v, 1.25);
    EXPECT_GT(a, 0.8);
    EXPECT_LT(a, 1.25);
}

// A coarse absolute encoder, 4096 counts per turn (step 2 pi / 4096 = 1.53e-3 rad), read at
// 10 kHz: a joint at 0.2 rad/s crosses a step every 77 samples, so the quantization error is a
// staircase correlated over tens of samples, not the white noise of variance step^2/12 the
// filters assume. Scored on the per-sample innovations, the bank preferred the fast models
// that follow the staircase (version 1.0.0 of the plugin, velocity RMSE in rad/s: ramp 0.585,
// sine 0.958; with the noise 0.392 and 0.0825); scored on blocks of the error's correlation
// time it keeps the slow ones (1.1.0: 0.0018, 0.0043; 0.00087, 0.0029). The bound, 0.01 rad/s,
// is 5 % of the ramp's speed.
constexpr double kCoarseStep_rad = 2.0 * std::numbers::pi / 4096.0;
constexpr double kCoarseRate_hz = 10000.0;

// Gaussian noise from a seeded generator (Box-Muller on the generator's bits, the same on every
// platform, unlike std::normal_distribution).
class GaussianNoise {
public:
    GaussianNoise(double sigma, std::uint64_t seed) : sigma_(sigma), rng_(seed) {}
    double operator()() {
        const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1p-53;  // (0, 1]
        const double u2 = static_cast<double>(rng_() >> 11) * 0x1p-53;          // [0, 1)
        return sigma_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

private:
    double sigma_;
    std::mt19937_64 rng_;
};

// The coarse encoder's readings of f (plus N(0, sigma) noise before the rounding, as the host's
// sensor model adds it) at 10 kHz for `seconds`, and what the plugin is told about it.
struct CoarseRun {
    Signal signal;
    std::vector<double> velocity;  // truth
    RunOptions options;
};

CoarseRun coarse_encoder(const std::function<double(double)>& f,
                         const std::function<double(double)>& df, double seconds, double sigma,
                         std::uint64_t seed) {
    CoarseRun run;
    const auto n = static_cast<std::size_t>(std::lround(seconds * kCoarseRate_hz));
    run.signal = sample_signal(regular_times(n, 1.0 / kCoarseRate_hz, 0.0), f);
    GaussianNoise noise(sigma, seed);
    for (std::size_t k = 0; k < n; ++k) {
        double& y = run.signal.position_rad[0][k];
        if (sigma > 0.0) y += noise();
        y = kCoarseStep_rad * std::round(y / kCoarseStep_rad);
        run.velocity.push_back(df(run.signal.time_s[k]));
    }
    run.options.sensor.quantization_step_rad = kCoarseStep_rad;
    run.options.sensor.noise_kind = sigma > 0.0 ? ESTBENCH_NOISE_GAUSSIAN : ESTBENCH_NOISE_NONE;
    run.options.sensor.noise_std_rad = sigma;
    if (sigma > 0.0) run.options.sensor.noise_bound_rad = 3.0 * sigma;
    return run;
}

double velocity_rmse_after(const Trace& out, const CoarseRun& run, double from_s) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < run.signal.samples(); ++k) {
        if (run.signal.time_s[k] < from_s) continue;
        const double e = out.velocity[0][k] - run.velocity[k];
        sum += e * e;
        ++count;
    }
    return std::sqrt(sum / static_cast<double>(count));
}

TEST(KalmanAdaptivePlugin, FollowsTheMotionNotTheStaircaseOfACoarseEncoderAt10kHz) {
    // A ramp at 0.2 rad/s (77 samples per step) and a sine of 0.3 rad at 0.25 Hz (up to
    // 0.47 rad/s, and turning points where it dwells on one count), 6 s each, scored after
    // 1 s; without noise, and with sigma = 2e-4 rad Gaussian noise before the rounding.
    const auto ramp_f = [](double t) { return 0.3 + 0.2 * t; };
    const auto ramp_v = [](double) { return 0.2; };
    const double w = 2.0 * std::numbers::pi * 0.25;
    const auto sine_f = [w](double t) { return 0.1 + 0.3 * std::sin(w * t); };
    const auto sine_v = [w](double t) { return 0.3 * w * std::cos(w * t); };
    for (const double sigma : {0.0, 2e-4}) {
        const CoarseRun ramp = coarse_encoder(ramp_f, ramp_v, 6.0, sigma, 7);
        const CoarseRun sine = coarse_encoder(sine_f, sine_v, 6.0, sigma, 8);
        const double ramp_rmse = velocity_rmse_after(run_plugin(kId, ramp.signal, ramp.options),
                                                     ramp, 1.0);
        const double sine_rmse = velocity_rmse_after(run_plugin(kId, sine.signal, sine.options),
                                                     sine, 1.0);
        std::cout << "sigma " << sigma << ": velocity RMSE ramp " << ramp_rmse << ", sine "
                  << sine_rmse << " rad/s\n";
        EXPECT_LT(ramp_rmse, 0.01) << "sigma " << sigma;
        EXPECT_LT(sine_rmse, 0.01) << "sigma " << sigma;
    }
}

TEST(KalmanAdaptivePlugin, RefusesBadBanks) {
    const Signal s = sample_signal(regular_times(3), parabola);
    for (const auto& [settings, fragment] :
         std::vector<std::pair<std::map<std::string, double>, std::string>>{
             {{{"q_c_min", 10.0}, {"q_c_max", 1.0}}, "q_c_max"},
             {{{"models", 2.5}}, "models must be an integer"}}) {
        try {
            run_plugin(kId, s, with_bound(0.026, settings));
            ADD_FAILURE() << "expected an error containing " << fragment;
        } catch (const PluginError& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace estbench::test

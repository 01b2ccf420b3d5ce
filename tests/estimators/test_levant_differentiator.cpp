// levant_differentiator plugin, loaded through the host: parabolas are fixed points (exact after
// convergence, over irregular steps and gaps); the outputs satisfy the implicit discrete
// inclusion of docs/estimators/levant_differentiator.md, checked here from consecutive outputs
// alone; no discretization chattering on a slow sine at 50 Hz and 10 kHz (total variation of
// the velocity estimate against the truth's); convergence as the noise vanishes; bad input.
#include "estimators/causal_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

namespace estbench::test {
namespace {

constexpr const char* kId = "levant_differentiator";

RunOptions bound(double lipschitz) {
    RunOptions options;
    options.settings = {{"lipschitz_bound", lipschitz}};
    return options;
}

TEST(LevantDifferentiatorPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    expect_declared_parameters(info, {{"lipschitz_bound", "rad/s^3", 30.0, 1e-9, 1e12}});
}

// A parabola has f''' = 0: once the differentiator has converged it stays exact, for regular,
// jittered and gapped times (the chain is propagated with the exact Taylor terms).
TEST(LevantDifferentiatorPlugin, ExactOnParabolasAfterConvergence) {
    const std::vector<Signal> signals = {
        sample_signal(regular_times(800), parabola),
        drop_samples(sample_signal(jittered_times(800, 0.4, 12), parabola),
                     {300, 301, 302, 303, 304, 305, 500, 650, 651})};
    for (const Signal& s : signals) {
        const Trace out = run_plugin(kId, s, bound(20.0));
        for (std::size_t k = 250; k < s.samples(); ++k) {
            const double t = s.time_s[k];
            ASSERT_NEAR(out.position[0][k], parabola(t), 1e-12) << k;
            ASSERT_NEAR(out.velocity[0][k], 0.9 - 0.7 * t, 1e-10) << k;
            ASSERT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << k;
        }
    }
}

// The documented discrete inclusion, from two consecutive outputs z(k-1), z(k) and the sample
// f_k alone: with e = z0(k) - f_k, the injections
//   u0 = -l2 L^(1/3) |e|^(2/3) sign e,  u1 = -l1 L^(2/3) |e|^(1/3) sign e,  u2 in -l0 L Sign(e)
// must give z2(k) = z2 + tau u2, z1(k) = z1 + tau z2 + tau u1 + tau^2 u2 and
// z0(k) = z0 + tau z1 + tau^2/2 z2 + tau u0 + tau^2 u1 + tau^3 u2.
TEST(LevantDifferentiatorPlugin, OutputsSatisfyTheImplicitDiscreteInclusion) {
    const double l0 = 1.1, l1 = 2.12, l2 = 2.0, lipschitz = 50.0;
    const Signal s = drop_samples(noisy_sine(Sine{}, jittered_times(3000, 0.5, 2, 0.005), 0.01, 8),
                                  {400, 401, 402, 1000});
    const Trace out = run_plugin(kId, s, bound(lipschitz));
    std::size_t sliding = 0, on_sample = 0;
    for (std::size_t k = 1; k < s.samples(); ++k) {
        const double tau = s.time_s[k] - s.time_s[k - 1];
        const double z0 = out.position[0][k - 1], z1 = out.velocity[0][k - 1], z2 = out.acceleration[0][k - 1];
        const double e = out.position[0][k] - s.position_rad[0][k];
        const double u2 = (out.acceleration[0][k] - z2) / tau;
        const double scale = 1.0 + std::fabs(z2) + lipschitz;
        if (e == 0.0) {
            ++on_sample;
            EXPECT_LE(std::fabs(u2), l0 * lipschitz * (1 + 1e-9)) << k;
        } else {
            ++sliding;
            ASSERT_NEAR(u2, -l0 * lipschitz * (e > 0 ? 1 : -1), 1e-8 * scale) << k;
        }
        const double sign = e > 0 ? 1.0 : e < 0 ? -1.0 : 0.0;
        const double u0 = -l2 * std::cbrt(lipschitz) * std::pow(std::fabs(e), 2.0 / 3.0) * sign;
        const double u1 = -l1 * std::pow(lipschitz, 2.0 / 3.0) * std::cbrt(std::fabs(e)) * sign;
        ASSERT_NEAR(out.velocity[0][k], z1 + tau * z2 + tau * u1 + tau * tau * u2,
                    1e-10 * (1 + std::fabs(z1) + std::fabs(z2)))
            << k;
        ASSERT_NEAR(out.position[0][k],
                    z0 + tau * z1 + 0.5 * tau * tau * z2 + tau * u0 + tau * tau * u1 + tau * tau * tau * u2,
                    1e-12 * (1 + std::fabs(z0)))
            << k;
    }
    EXPECT_GT(sliding, 100u);  // the noisy signal exercises both branches
    std::cout << "sliding steps " << sliding << ", on-sample steps " << on_sample << "\n";
}

// No discretization chattering: on a noise-free slow sine (0.5 Hz, |f'''| = pi^3 < L), the
// velocity estimate's total variation over 10 s stays within 1 % of the truth's, at 50 Hz and
// at 10 kHz; the acceleration's within 2 %.
TEST(LevantDifferentiatorPlugin, DoesNotChatterOnASlowSineAt50HzAnd10kHz) {
    const Sine sine{std::numbers::pi, 0.3};
    const double lipschitz = 2.0 * std::pow(std::numbers::pi, 3);
    for (double rate_hz : {50.0, 10000.0}) {
        const std::size_t n = static_cast<std::size_t>(14.0 * rate_hz);
        const Signal s = sample_signal(regular_times(n, 1.0 / rate_hz, 0.0),
                                       [&](double t) { return sine.position(t); });
        const Trace out = run_plugin(kId, s, bound(lipschitz));
        const std::size_t from = static_cast<std::size_t>(4.0 * rate_hz);
        std::vector<double> velocity, acceleration;
        for (double t : s.time_s) {
            velocity.push_back(sine.velocity(t));
            acceleration.push_back(sine.acceleration(t));
        }
        const double truth_v = total_variation(velocity, from, n), truth_a = total_variation(acceleration, from, n);
        const double tv_v = total_variation(out.velocity[0], from, n);
        const double tv_a = total_variation(out.acceleration[0], from, n);
        std::cout << rate_hz << " Hz: TV velocity " << tv_v << " (truth " << truth_v
                  << "), acceleration " << tv_a << " (truth " << truth_a << ")\n";
        EXPECT_LT(tv_v, 1.01 * truth_v) << rate_hz;
        EXPECT_LT(tv_a, 1.02 * truth_a) << rate_hz;
        EXPECT_LT(rms_error(out.velocity[0], s.time_s, [&](double t) { return sine.velocity(t); }, from),
                  rate_hz == 50.0 ? 0.01 : 1e-5);
    }
}

// As the noise vanishes the errors do, at the rate of the continuous differentiator's accuracy
// (velocity ~ L^(1/3) d^(2/3), acceleration ~ L^(2/3) d^(1/3)).
TEST(LevantDifferentiatorPlugin, ConvergesOnASineAsTheNoiseVanishes) {
    const Sine sine;
    const std::vector<double> times = regular_times(20000, 1e-3, 0.0);
    double previous_velocity = 1e9, previous_acceleration = 1e9;
    for (double noise : {1e-2, 1e-3, 1e-4, 1e-5}) {
        const Signal s = noisy_sine(sine, times, noise, 13);
        const Trace out = run_plugin(kId, s, bound(60.0));
        const double velocity = rms_error(out.velocity[0], s.time_s,
                                          [&](double t) { return sine.velocity(t); }, 3000);
        const double acceleration = rms_error(out.acceleration[0], s.time_s,
                                              [&](double t) { return sine.acceleration(t); }, 3000);
        std::cout << "d = " << noise << ": velocity RMSE " << velocity << ", acceleration " << acceleration << "\n";
        EXPECT_LT(velocity, 0.5 * previous_velocity) << noise;
        EXPECT_LT(acceleration, 0.8 * previous_acceleration) << noise;
        previous_velocity = velocity;
        previous_acceleration = acceleration;
    }
}

// A gap of 0.5 s in a sine at 1 kHz: finite estimates, and back to the no-gap accuracy within
// the differentiator's convergence time (0.55 s here for L = 60, as at the start from rest).
TEST(LevantDifferentiatorPlugin, RecoversAfterALongGap) {
    const Sine sine;
    std::vector<std::size_t> dropped;
    for (std::size_t k = 3000; k < 3500; ++k) dropped.push_back(k);
    const Signal s = drop_samples(sample_signal(regular_times(6000, 1e-3, 0.0),
                                                [&](double t) { return sine.position(t); }),
                                  dropped);
    const Trace out = run_plugin(kId, s, bound(60.0));
    for (std::size_t k = 0; k < s.samples(); ++k) ASSERT_TRUE(std::isfinite(out.velocity[0][k])) << k;
    for (std::size_t k = 3000 + 700; k < s.samples(); ++k)  // 0.7 s after the gap
        ASSERT_NEAR(out.velocity[0][k], sine.velocity(s.time_s[k]), 1e-3) << k;
}

TEST(LevantDifferentiatorPlugin, RejectsBadSamples) { expect_rejects_bad_samples(kId, bound(100.0)); }

}  // namespace
}  // namespace estbench::test

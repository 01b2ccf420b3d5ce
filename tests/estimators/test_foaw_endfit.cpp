// foaw_endfit plugin, loaded through the host: exact slopes on noise-free ramps, the window cap,
// secants and exact accelerations on parabolas, irregular times and gaps, the band and its
// defaults, and the incremental algorithm against the plain one on long noisy sequences.
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench::test {
namespace {

constexpr const char* kId = "foaw_endfit";

TEST(FoawEndFitPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 2u);
    expect_declared_parameters(info, {
        {"band", "rad", 0.0, 0.0, 100.0},
        {"window_max", "samples", 16.0, 1.0, 4096.0},
        {"acceleration_band", "rad/s", 0.0, 0.0, 1e6},
        {"window_max_s", "s", 0.0, 0.0, 10.0},
        {"algorithm", "", 0.0, 0.0, 1.0},
    });
}

TEST(FoawEndFitPlugin, ExactSlopeOnNoiseFreeRamp) {
    const Signal s = sample_signal(regular_times(200), ramp);
    for (double algorithm : {0.0, 1.0}) {
        const Trace out = run_plugin(kId, s, with_bound(0.026, {{"algorithm", algorithm}}));
        EXPECT_EQ(out.velocity[0][0], 0.0);
        EXPECT_EQ(out.acceleration[0][1], 0.0);
        for (std::size_t k = 1; k < s.samples(); ++k) {
            EXPECT_EQ(out.position[0][k], s.position_rad[0][k]);
            EXPECT_NEAR(out.velocity[0][k], 1.3, 1e-11) << "k = " << k;
            if (k >= 2) {
                EXPECT_NEAR(out.acceleration[0][k], 0.0, 1e-9) << "k = " << k;
            }
        }
    }
}

// One sample of the ramp is off by 0.01 < d. Every window passes, so the window is always the
// cap, and the estimate differs from the slope at exactly two samples: the perturbed one itself
// (the newest of its window) and the one whose window of window_max intervals ends at it.
// Across a gap the cap counts the samples received, not the time.
TEST(FoawEndFitPlugin, WindowReachesTheCapAndNoFurther) {
    const std::size_t perturbed = 40;
    Signal s = sample_signal(regular_times(120), ramp);
    s.position_rad[0][perturbed] += 0.01;
    auto expect_cap = [&](const Signal& signal, const Trace& out, std::size_t cap) {
        for (std::size_t k = 1; k < signal.samples(); ++k) {
            if (k == perturbed || k == perturbed + cap) {
                const std::size_t start = k - cap;
                const double secant = (signal.position_rad[0][k] - signal.position_rad[0][start]) /
                                      (signal.time_s[k] - signal.time_s[start]);
                EXPECT_EQ(out.velocity[0][k], secant) << "cap " << cap << ", k = " << k;
                EXPECT_GT(std::fabs(out.velocity[0][k] - 1.3), 0.001) << "cap " << cap;
            } else {
                EXPECT_NEAR(out.velocity[0][k], 1.3, 1e-11) << "cap " << cap << ", k = " << k;
            }
        }
    };
    for (std::size_t cap : {16u, 5u})
        expect_cap(s, run_plugin(kId, s, with_bound(0.026, {{"window_max", static_cast<double>(cap)}})),
                   cap);
    const Signal gapped = drop_samples(s, {45, 46, 47, 48, 49, 50, 51});  // 7 lost after it
    ASSERT_EQ(gapped.missed_samples[45], 7u);
    expect_cap(gapped, run_plugin(kId, gapped, with_bound(0.026)), 16);
}

// With a wide band every window passes: the velocity is the secant over the window (the whole
// history before the cap is reached, window_max intervals after), and the velocities of full
// windows lie on a line of slope 2 c2, so the acceleration is exact once they fill a window.
TEST(FoawEndFitPlugin, ParabolaGivesTheSecantAndTheExactAcceleration) {
    const Signal s = sample_signal(regular_times(120), parabola);
    const Trace out = run_plugin(kId, s, with_bound(0.026, {{"band", 1.0}}));
    for (std::size_t k = 1; k < s.samples(); ++k) {
        const std::size_t start = k < 16 ? 0 : k - 16;
        EXPECT_NEAR(out.velocity[0][k], 0.9 - 0.35 * (s.time_s[k] + s.time_s[start]), 1e-10)
            << "k = " << k;
        if (k >= 32) {
            EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << "k = " << k;
        }
    }
}

TEST(FoawEndFitPlugin, IrregularTimesAndGapsUseActualTimes) {
    const Signal full = sample_signal(jittered_times(400, 0.45, 9), ramp);
    const Signal s = drop_samples(full, {30, 31, 32, 100, 250, 251});
    const Trace out = run_plugin(kId, s, with_bound(0.026));
    for (std::size_t k = 1; k < s.samples(); ++k)
        EXPECT_NEAR(out.velocity[0][k], 1.3, 1e-10) << "k = " << k;
    const Signal p = drop_samples(sample_signal(jittered_times(200, 0.45, 10), parabola), {60, 61});
    const Trace secants = run_plugin(kId, p, with_bound(0.026, {{"band", 1.0}}));
    for (std::size_t k = 16; k < p.samples(); ++k)
        EXPECT_NEAR(secants.velocity[0][k], 0.9 - 0.35 * (p.time_s[k] + p.time_s[k - 16]), 1e-10)
            << "k = " << k;
}

// Zero signal with one sample at 0.02 rad. On the sample after it, window 2 (slope 0) passes
// when d >= 0.02, else only window 1 does, whose slope is -0.02/T.
double velocity_after_spike(const RunOptions& options) {
    Signal s = sample_signal(regular_times(30), [](double) { return 0.0; });
    s.position_rad[0][20] = 0.02;
    return run_plugin(kId, s, options).velocity[0][21];
}

TEST(FoawEndFitPlugin, BandDefaultsToTheSensorsErrorBound) {
    EXPECT_NEAR(velocity_after_spike(with_bound(0.015)), -0.02 / kOddPeriod_s, 1e-12);
    RunOptions quantized = with_bound(0.015);
    quantized.sensor.quantization_step_rad = 0.012;  // d = 0.015 + 0.006
    EXPECT_EQ(velocity_after_spike(quantized), 0.0);
    EXPECT_EQ(velocity_after_spike(with_bound(0.015, {{"band", 0.03}})), 0.0);
    RunOptions steps_only;
    steps_only.sensor.quantization_step_rad = 0.05;  // d = 0.025
    EXPECT_EQ(velocity_after_spike(steps_only), 0.0);
}

void expect_error(const RunOptions& options, const std::string& fragment,
                  Signal s = sample_signal(regular_times(3), ramp)) {
    try {
        run_plugin(kId, s, options);
        ADD_FAILURE() << "expected an error containing '" << fragment << "'";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(FoawEndFitPlugin, RejectsMissingBandBadParametersAndBadSamples) {
    expect_error(RunOptions{}, "no band d");
    expect_error(with_bound(0.0), "band d would be 0");
    expect_error(with_bound(0.026, {{"window_max", 2.5}}), "window_max must be a whole number");
    expect_error(with_bound(0.026, {{"algorithm", 0.5}}), "algorithm must be a whole number");
    expect_error(with_bound(0.026), "strictly increase", sample_signal({0.0, 0.1, 0.05}, ramp));
    Signal nan = sample_signal(regular_times(3), ramp);
    nan.position_rad[0][1] = INFINITY;
    expect_error(with_bound(0.026), "joint 1 is not finite", nan);
}

// A velocity step (a kink in position): with a tiny acceleration band the acceleration FOAW
// keeps to the velocities after the step (slope 0); with a huge one every window passes and the
// acceleration is (v_k - v_{k-16}) / (16 T). The default band, 2d/T with d = 1e-6 rad, is
// tiny here.
TEST(FoawEndFitPlugin, AccelerationBandParameter) {
    const std::size_t kink = 40;
    const double slope = 0.5;
    const std::vector<double> times = regular_times(80);
    const Signal s = sample_signal(times, [&](double t) {
        return t > times[kink] ? slope * (t - times[kink]) : 0.0;
    });
    const std::size_t k = kink + 3;
    const auto acceleration = [&](double band) {
        return run_plugin(kId, s, with_bound(1e-6, {{"acceleration_band", band}})).acceleration[0][k];
    };
    EXPECT_NEAR(acceleration(1e3), slope / (16 * kOddPeriod_s), 1e-9);
    EXPECT_NEAR(acceleration(1e-9), 0.0, 1e-9);
    EXPECT_NEAR(acceleration(0.0), 0.0, 1e-9);
}

// Long noisy sequences, six joints, regular and irregular times with gaps, two caps: the
// incremental O(window) algorithm gives the same bits as the plain O(window^2) one.
TEST(FoawEndFitPlugin, IncrementalAndPlainAlgorithmsGiveIdenticalOutputs) {
    const std::size_t n = 20000;
    const std::vector<std::vector<double>> time_sets = {
        regular_times(n, 0.02, 0.3), jittered_times(n, 0.3, 21, 0.001, 0.0)};
    for (const std::vector<double>& times : time_sets) {
        Signal s;
        s.time_s = times;
        for (std::size_t c = 0; c < 6; ++c) {
            UniformNoise noise(0.026, 1000 + c);
            std::vector<double> y;
            const double joint = static_cast<double>(c);
            for (double t : times) y.push_back((0.5 + 0.2 * joint) * std::sin((1.0 + joint) * t) + noise());
            s.position_rad.push_back(y);
        }
        std::vector<std::size_t> dropped;
        for (std::size_t k = 500; k < n; k += 1733) dropped.push_back(k);
        const Signal gapped = drop_samples(s, dropped);
        for (double cap : {16.0, 64.0}) {
            const Trace fast = run_plugin(kId, gapped, with_bound(0.026, {{"window_max", cap}}));
            const Trace plain =
                run_plugin(kId, gapped, with_bound(0.026, {{"window_max", cap}, {"algorithm", 1}}));
            for (std::size_t c = 0; c < 6; ++c) {
                EXPECT_EQ(fast.velocity[c], plain.velocity[c]) << "joint " << c << ", cap " << cap;
                EXPECT_EQ(fast.acceleration[c], plain.acceleration[c]) << "joint " << c;
            }
        }
    }
}

// window_max_s (shared by both FOAW plugins): with a band so wide that every window passes, the
// window is the longest whose span t_k - t_{k-i} is within the cap (at least 1 interval). On the
// parabola, end-fit's slope is the secant over that span and best-fit's the least-squares
// slope, computed here directly from the window's samples (mean-centred sums).
std::size_t longest_window_within(const std::vector<double>& t, std::size_t k, double cap_s) {
    std::size_t i = 1;
    while (i + 1 <= k && t[k] - t[k - i - 1] <= cap_s) ++i;
    return i;
}

double least_squares_slope(const Signal& s, std::size_t k, std::size_t i) {
    double mean_t = 0.0, mean_y = 0.0;
    for (std::size_t j = k - i; j <= k; ++j) {
        mean_t += s.time_s[j];
        mean_y += s.position_rad[0][j];
    }
    mean_t /= static_cast<double>(i + 1);
    mean_y /= static_cast<double>(i + 1);
    double stt = 0.0, sty = 0.0;
    for (std::size_t j = k - i; j <= k; ++j) {
        stt += (s.time_s[j] - mean_t) * (s.time_s[j] - mean_t);
        sty += (s.time_s[j] - mean_t) * (s.position_rad[0][j] - mean_y);
    }
    return sty / stt;
}

TEST(FoawWindowCapInSeconds, WindowSpansTheCapAtEveryRateAcrossJitterAndGaps) {
    const double cap_s = 0.00855;  // 8 periods at 1 kHz, 85 at 10 kHz
    for (double rate_hz : {1000.0, 10000.0}) {
        const double period_s = 1.0 / rate_hz;
        const std::size_t n = static_cast<std::size_t>(0.1 * rate_hz);
        const Signal regular = sample_signal(regular_times(n, period_s, 0.3), parabola);
        std::vector<std::size_t> dropped;
        for (std::size_t k = 30; k < n; k += 41) dropped.push_back(k);
        const Signal irregular =
            drop_samples(sample_signal(jittered_times(n, 0.4, 5, period_s, 0.3), parabola), dropped);
        for (const Signal* s : {&regular, &irregular}) {
            RunOptions options = with_bound(0.026, {{"band", 1.0}, {"window_max_s", cap_s}});
            options.nominal_period_s = period_s;
            const Trace endfit = run_plugin(kId, *s, options);
            const Trace bestfit = run_plugin("foaw_bestfit", *s, options);
            std::size_t longest = 0;
            for (std::size_t k = 1; k < s->samples(); ++k) {
                const std::size_t i = longest_window_within(s->time_s, k, cap_s);
                longest = std::max(longest, i);
                const double secant = (s->position_rad[0][k] - s->position_rad[0][k - i]) /
                                      (s->time_s[k] - s->time_s[k - i]);
                EXPECT_NEAR(endfit.velocity[0][k], secant, 1e-9) << rate_hz << " Hz, k = " << k;
                EXPECT_NEAR(bestfit.velocity[0][k], least_squares_slope(*s, k, i), 1e-8)
                    << rate_hz << " Hz, k = " << k;
            }
            if (s == &regular) {
                EXPECT_EQ(longest, rate_hz == 1000.0 ? 8u : 85u);
                // Mid-window slope of the parabola: the window is the cap's whole periods.
                const std::size_t k = s->samples() - 1;
                const double span_s = static_cast<double>(longest) * period_s;
                EXPECT_NEAR(endfit.velocity[0][k], 0.9 - 0.7 * (s->time_s[k] - 0.5 * span_s), 1e-9);
            }
        }
    }
}

TEST(FoawWindowCapInSeconds, RejectsACapThatNeedsTooLongAHistory) {
    const Signal s = sample_signal(regular_times(3, 1e-6, 0.0), ramp);
    for (const char* id : {kId, "foaw_bestfit"}) {
        try {
            RunOptions options = with_bound(0.026, {{"window_max_s", 5.0}});
            run_plugin(id, s, options);
            ADD_FAILURE() << "expected an error";
        } catch (const PluginError& e) {
            EXPECT_NE(std::string(e.what()).find("window_max_s = 5 s"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace estbench::test

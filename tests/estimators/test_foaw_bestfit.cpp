// foaw_bestfit plugin, loaded through the host: exact slopes on ramps, least-squares slopes and
// exact accelerations on parabolas, both band tests, irregular times and gaps, and the
// velocity precision of the two band tests on the noisy sine of estimators.md (with the
// acceleration precision beside the Kalman filter's).
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

namespace estbench::test {
namespace {

constexpr const char* kId = "foaw_bestfit";

TEST(FoawBestFitPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 2u);
    expect_declared_parameters(info, {
        {"band", "rad", 0.0, 0.0, 100.0},
        {"window_max", "samples", 16.0, 1.0, 4096.0},
        {"acceleration_band", "rad/s", 0.0, 0.0, 1e6},
        {"window_max_s", "s", 0.0, 0.0, 10.0},
        {"band_test", "", 0.0, 0.0, 1.0},
        {"algorithm", "", 0.0, 0.0, 1.0},
    });
}

TEST(FoawBestFitPlugin, ExactSlopeOnRampsWithRegularIrregularAndGappedTimes) {
    const Signal regular = sample_signal(regular_times(200), ramp);
    const Signal irregular =
        drop_samples(sample_signal(jittered_times(300, 0.45, 4), ramp), {50, 51, 52, 53, 180});
    for (const Signal* s : {&regular, &irregular}) {
        for (double test : {0.0, 1.0}) {
            const Trace out = run_plugin(kId, *s, with_bound(0.026, {{"band_test", test}}));
            for (std::size_t k = 1; k < s->samples(); ++k) {
                EXPECT_NEAR(out.velocity[0][k], 1.3, 1e-10) << "band_test " << test << ", k = " << k;
                if (k >= 2) {
                    EXPECT_NEAR(out.acceleration[0][k], 0.0, 1e-7) << "k = " << k;
                }
            }
        }
    }
}

// With a wide band every window passes. For equal steps the least-squares slope of a parabola
// is its derivative at the window's mean time, 0.9 - 0.7 (t_k - W/2); those velocities lie on
// a line of slope 2 c2, so the acceleration is exact once they fill a window.
TEST(FoawBestFitPlugin, ParabolaGivesTheMidWindowSlopeAndTheExactAcceleration) {
    const Signal s = sample_signal(regular_times(120), parabola);
    for (double test : {0.0, 1.0}) {
        const Trace out = run_plugin(kId, s, with_bound(0.026, {{"band", 1.0}, {"band_test", test}}));
        for (std::size_t k = 1; k < s.samples(); ++k) {
            const std::size_t start = k < 16 ? 0 : k - 16;
            const double mid_time = 0.5 * (s.time_s[k] + s.time_s[start]);
            EXPECT_NEAR(out.velocity[0][k], 0.9 - 0.7 * mid_time, 1e-10) << "k = " << k;
            if (k >= 32) {
                EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << "k = " << k;
            }
        }
    }
}

// The newest sample alone off by 0.05 rad, d = 0.026: the least-squares line passes window 5
// (slope delta/(7T)); the line through the newest sample passes window 2 (slope delta/(2T)).
// test_foaw_window.cpp derives both.
TEST(FoawBestFitPlugin, BandTestsDifferOnAnOutlierAtTheNewestSample) {
    Signal s = sample_signal(regular_times(30), [](double) { return 0.0; });
    s.position_rad[0][29] = 0.05;
    const Trace ls = run_plugin(kId, s, with_bound(0.026));
    EXPECT_NEAR(ls.velocity[0][29], 0.05 / (7 * kOddPeriod_s), 1e-12);
    const Trace anchored = run_plugin(kId, s, with_bound(0.026, {{"band_test", 1}}));
    EXPECT_NEAR(anchored.velocity[0][29], 0.05 / (2 * kOddPeriod_s), 1e-12);
}

// estimators.md: on a noisy 0.5 Hz sine at 50 Hz, d = 0.026, cap 16, velocity RMSE was about
// 0.80 rad/s with the line anchored at y_k and 0.48 rad/s with the least-squares line. An
// amplitude of 0.65 rad reproduces both (measured: 0.800 and 0.482 over 6 joints x 20 s;
// 0.813 and 0.483 over 60 s). At 1 rad they are 0.82 and 0.56: the least-squares figure grows
// with the amplitude, the anchored one hardly moves.
TEST(FoawBestFitPlugin, ReproducesTheVelocityRmseOfBothBandTestsOnTheNoisySine) {
    const double amplitude = 0.65, omega = 2 * std::numbers::pi * 0.5, d = 0.026;
    const std::vector<double> times = regular_times(1000, 0.02, 0.3);
    Signal s;
    s.time_s = times;
    for (std::uint64_t seed = 0; seed < 6; ++seed) {  // six joints, six noise streams
        UniformNoise noise(d, 500 + seed);
        std::vector<double> y;
        for (double t : times) y.push_back(amplitude * std::sin(omega * t) + noise());
        s.position_rad.push_back(y);
    }
    struct Rmse { double velocity, acceleration; };
    auto rmse = [&](const std::string& id, std::map<std::string, double> settings) {
        const Trace out = run_plugin(id, s, with_bound(d, std::move(settings)));
        std::vector<double> velocity_errors, acceleration_errors;
        for (std::size_t c = 0; c < s.joints(); ++c)
            for (std::size_t k = 20; k < s.samples(); ++k) {
                const double phase = omega * times[k];
                velocity_errors.push_back(out.velocity[c][k] - amplitude * omega * std::cos(phase));
                acceleration_errors.push_back(out.acceleration[c][k] +
                                              amplitude * omega * omega * std::sin(phase));
            }
        return Rmse{rms(velocity_errors), rms(acceleration_errors)};
    };
    const Rmse least_squares = rmse(kId, {});
    const Rmse anchored = rmse(kId, {{"band_test", 1}});
    const Rmse end_fit = rmse("foaw_endfit", {});
    const Rmse kalman = rmse("kalman", {});
    auto print = [](const char* name, const Rmse& r) {
        std::cout << name << ": velocity RMSE " << r.velocity << " rad/s, acceleration RMSE "
                  << r.acceleration << " rad/s^2\n";
    };
    print("foaw_bestfit (least-squares line)", least_squares);
    print("foaw_bestfit (anchored at y_k)   ", anchored);
    print("foaw_endfit                      ", end_fit);
    print("kalman (q = 0.01)                ", kalman);
    EXPECT_NEAR(anchored.velocity, 0.80, 0.02);
    EXPECT_NEAR(least_squares.velocity, 0.48, 0.02);
    EXPECT_LT(least_squares.velocity, end_fit.velocity);
    // The default acceleration band 2d/T keeps best-fit's acceleration near the Kalman filter's.
    EXPECT_LT(least_squares.acceleration, 1.5 * kalman.acceleration);
}

TEST(FoawBestFitPlugin, RejectsMissingBandAndFractionalBandTest) {
    const Signal s = sample_signal(regular_times(3), ramp);
    try {
        run_plugin(kId, s, RunOptions{});
        ADD_FAILURE() << "expected an error";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("no band d"), std::string::npos) << e.what();
    }
    try {
        run_plugin(kId, s, with_bound(0.026, {{"band_test", 0.5}}));
        ADD_FAILURE() << "expected an error";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("band_test must be a whole number"), std::string::npos)
            << e.what();
    }
}

// The incremental hull algorithm against the plain O(n^2) one through the plugin: velocities
// and accelerations (the acceleration FOAW runs on the velocities, with its own band) equal bit
// for bit, both band tests, regular and jittered times with gaps, caps 16, 64 and 256, and an
// encoder-like quantized signal (band = half a step: ties on the band edge).
TEST(FoawBestFitPlugin, IncrementalAndPlainAlgorithmsGiveIdenticalOutputs) {
    auto make = [](const std::vector<double>& times, double step_rad) {
        Signal s;
        s.time_s = times;
        for (std::size_t c = 0; c < 6; ++c) {
            UniformNoise noise(step_rad > 0.0 ? 0.0 : 0.026, 1000 + c);
            std::vector<double> y;
            const double joint = static_cast<double>(c);
            for (double t : times) {
                const double x = (0.5 + 0.2 * joint) * std::sin((1.0 + joint) * t) + noise();
                y.push_back(step_rad > 0.0 ? step_rad * std::round(x / step_rad) : x);
            }
            s.position_rad.push_back(y);
        }
        std::vector<std::size_t> dropped;
        for (std::size_t k = 500; k < times.size(); k += 733) dropped.push_back(k);
        return drop_samples(s, dropped);
    };
    struct Case { std::size_t samples; double cap; };
    for (const Case& c : {Case{8000, 16.0}, Case{8000, 64.0}, Case{2500, 256.0}}) {
        const std::vector<std::vector<double>> time_sets = {
            regular_times(c.samples, 0.02, 0.3), jittered_times(c.samples, 0.3, 21, 0.001, 0.0)};
        for (const std::vector<double>& times : time_sets) {
            for (double step_rad : {0.0, 0x1p-12}) {
                const Signal s = make(times, step_rad);
                RunOptions options = with_bound(step_rad > 0.0 ? 0.0 : 0.026);
                if (step_rad > 0.0) options.sensor.quantization_step_rad = step_rad;
                for (double test : {0.0, 1.0}) {
                    options.settings = {{"window_max", c.cap}, {"band_test", test}};
                    const Trace fast = run_plugin(kId, s, options);
                    options.settings["algorithm"] = 1;
                    const Trace plain = run_plugin(kId, s, options);
                    for (std::size_t j = 0; j < 6; ++j) {
                        EXPECT_EQ(fast.velocity[j], plain.velocity[j])
                            << "joint " << j << ", cap " << c.cap << ", band_test " << test
                            << ", step " << step_rad;
                        EXPECT_EQ(fast.acceleration[j], plain.acceleration[j])
                            << "joint " << j << ", cap " << c.cap << ", band_test " << test;
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace estbench::test

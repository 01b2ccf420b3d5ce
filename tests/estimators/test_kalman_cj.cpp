// kalman_cj (the Kalman family's 4-state, constant-jerk member), loaded through the host:
// exact on cubics (its model's trajectories) over regular and irregular steps and gaps, with
// and without the steady state; variances consistent on data drawn from its model.
#include "estimators/kalman_family_checks.hpp"
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace estbench::test {
namespace {

constexpr const char* kId = "kalman_cj";

double cubic(double t) { return parabola(t) + 0.12 * t * t * t; }
double cubic_velocity(double t) { return 0.9 - 0.7 * t + 0.36 * t * t; }
double cubic_acceleration(double t) { return -0.7 + 0.72 * t; }

TEST(KalmanCjPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_TRUE(info.reports_variance);
    expect_declared_parameters(info, {
        {"q", "(rad/s^3)^2", 1.0, 0.0, 1e12},
        {"noise_model", "", 0.0, 0.0, 1.0},
        {"q_c", "(rad/s^4)^2/Hz", 50.0, 0.0, 1e15},
        {"r", "rad^2", 0.0, 0.0, 1e6},
        {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6},
        {"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9},
        {"initial_jerk_std", "rad/s^3", 1000.0, 0.0, 1e12},
        {"steady_state", "", 1.0, 0.0, 1.0},
    });
}

TEST(KalmanCjPlugin, TracksCubicsExactlyAfterStartup) {
    const Signal regular = sample_signal(regular_times(1500), cubic);
    const Signal gaps = drop_samples(sample_signal(jittered_times(1600, 0.4, 11), cubic),
                                     {300, 301, 302, 700, 1100, 1101});
    for (const Signal* s : {&regular, &gaps})
        for (double model : {0.0, 1.0})
            for (double steady : {0.0, 1.0}) {
                SCOPED_TRACE(::testing::Message() << "model " << model << " steady " << steady);
                const Trace out = run_plugin(
                    kId, *s, with_bound(0.026, {{"noise_model", model}, {"steady_state", steady}}));
                for (std::size_t k = 1000; k < s->samples(); ++k) {
                    const double t = s->time_s[k];
                    const double scale = 1.0 + t * t * t;  // the cubic's size at t
                    EXPECT_NEAR(out.position[0][k], cubic(t), 1e-12 * scale) << "k = " << k;
                    EXPECT_NEAR(out.velocity[0][k], cubic_velocity(t), 1e-11 * scale);
                    EXPECT_NEAR(out.acceleration[0][k], cubic_acceleration(t), 1e-10 * scale);
                }
            }
}

TEST(KalmanCjPlugin, VariancesAreConsistentOnDataDrawnFromTheModel) {
    const double period = 0.02, q = 1.0, r = 1e-4;
    const ModelData data = draw_from_model(4, 6, 6000, period, q, r, 5);
    for (double steady : {0.0, 1.0}) {
        RunOptions options;
        options.settings = {{"q", q}, {"r", r}, {"steady_state", steady}};
        const Trace out = run_plugin(kId, data.measured, options);
        const double p = nees(out.position, data.position, out.position_variance, 300);
        const double v = nees(out.velocity, data.velocity, out.velocity_variance, 300);
        const double a = nees(out.acceleration, data.acceleration, out.acceleration_variance, 300);
        std::cout << "NEES (steady_state " << steady << "): position " << p << ", velocity " << v
                  << ", acceleration " << a << "\n";
        for (double value : {p, v, a}) {
            EXPECT_GT(value, 0.9);
            EXPECT_LT(value, 1.1);
        }
    }
}

TEST(KalmanCjPlugin, GapWidensTheReportedVariance) {
    const Signal s = drop_samples(sample_signal(regular_times(400, 0.02, 0.0), cubic),
                                  {300, 301, 302, 303, 304});
    const Trace out = run_plugin(kId, s, with_bound(0.026));
    EXPECT_GT(out.velocity_variance[0][300], 1.3 * out.velocity_variance[0][299]);
    EXPECT_GT(out.acceleration_variance[0][300], out.acceleration_variance[0][299]);
}

}  // namespace
}  // namespace estbench::test

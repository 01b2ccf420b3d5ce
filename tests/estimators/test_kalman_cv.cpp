// kalman_cv (the Kalman family's 2-state, constant-velocity member), loaded through the host:
// exact on ramps (its model's trajectories) over regular and irregular steps and gaps, with
// and without the steady state; variances consistent on data drawn from its model (NEES near
// 1, the acceleration's difference-of-velocities variance included); bad input.
#include "estimators/kalman_family_checks.hpp"
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace estbench::test {
namespace {

constexpr const char* kId = "kalman_cv";

TEST(KalmanCvPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_TRUE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 50u);
    expect_declared_parameters(info, {
        {"q", "(rad/s)^2", 1e-4, 0.0, 1e12},
        {"noise_model", "", 0.0, 0.0, 1.0},
        {"q_c", "(rad/s^2)^2/Hz", 5e-3, 0.0, 1e15},
        {"r", "rad^2", 0.0, 0.0, 1e6},
        {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6},
        {"steady_state", "", 1.0, 0.0, 1.0},
    });
}

void expect_exact_on_ramp(const Signal& s, const std::map<std::string, double>& settings) {
    const Trace out = run_plugin(kId, s, with_bound(0.026, settings));
    for (std::size_t k = 1000; k < s.samples(); ++k) {
        EXPECT_NEAR(out.position[0][k], ramp(s.time_s[k]), 1e-10) << "k = " << k;
        EXPECT_NEAR(out.velocity[0][k], 1.3, 1e-9) << "k = " << k;
        EXPECT_NEAR(out.acceleration[0][k], 0.0, 1e-7) << "k = " << k;
    }
}

TEST(KalmanCvPlugin, TracksRampsExactlyAfterStartup) {
    const Signal regular = sample_signal(regular_times(1500), ramp);
    const Signal gaps = drop_samples(sample_signal(jittered_times(1600, 0.4, 11), ramp),
                                     {300, 301, 302, 700, 1100, 1101});
    for (const Signal* s : {&regular, &gaps})
        for (double model : {0.0, 1.0})
            for (double steady : {0.0, 1.0}) {
                SCOPED_TRACE(::testing::Message() << "model " << model << " steady " << steady);
                expect_exact_on_ramp(*s, {{"noise_model", model}, {"steady_state", steady}});
            }
}

TEST(KalmanCvPlugin, VariancesAreConsistentOnDataDrawnFromTheModel) {
    const double period = 0.02, q = 1e-3, r = 1e-4;
    const ModelData data = draw_from_model(2, 6, 6000, period, q, r, 77);
    for (double steady : {0.0, 1.0}) {
        RunOptions options;
        options.settings = {{"q", q}, {"r", r}, {"steady_state", steady}};
        const Trace out = run_plugin(kId, data.measured, options);
        const double p = nees(out.position, data.position, out.position_variance, 200);
        const double v = nees(out.velocity, data.velocity, out.velocity_variance, 200);
        const double a = nees(out.acceleration, data.acceleration, out.acceleration_variance, 200);
        std::cout << "NEES (steady_state " << steady << "): position " << p << ", velocity " << v
                  << ", acceleration " << a << "\n";
        for (double value : {p, v, a}) {
            EXPECT_GT(value, 0.9);
            EXPECT_LT(value, 1.1);
        }
    }
}

// The reported variances against the 2-state recursion written out here, over jittered
// steps and gaps: P- = F P F' + diag(0, q dt/T), K = P- H' / (P-00 + R), P = (I - K H) P-.
TEST(KalmanCvPlugin, CovarianceFollowsTheRecursionOverIrregularStepsAndGaps) {
    const double period = 0.02, q = 3e-3, r = 1e-4;
    const Signal s = drop_samples(sample_signal(jittered_times(400, 0.5, 3, period, 0.0), ramp),
                                  {50, 51, 52, 53, 54, 200});
    RunOptions options;
    options.nominal_period_s = period;
    options.settings = {{"q", q}, {"r", r}, {"initial_velocity_std", 3.0}};
    const Trace out = run_plugin(kId, s, options);
    double p00 = r, p01 = 0.0, p11 = 9.0;
    for (std::size_t k = 0; k < s.samples(); ++k) {
        if (k > 0) {
            const double dt = s.time_s[k] - s.time_s[k - 1];
            const double a00 = p00 + 2 * dt * p01 + dt * dt * p11, a01 = p01 + dt * p11,
                         a11 = p11 + q * dt / period;
            const double k0 = a00 / (a00 + r), k1 = a01 / (a00 + r);
            p00 = (1 - k0) * a00;
            p01 = (1 - k0) * a01;
            p11 = a11 - k1 * a01;
        }
        EXPECT_NEAR(out.position_variance[0][k], p00, 1e-9 * p00) << "k = " << k;
        EXPECT_NEAR(out.velocity_variance[0][k], p11, 1e-9 * p11) << "k = " << k;
    }
    // A gap widens the position variance before its correction: here, after 5 lost samples.
    EXPECT_EQ(s.missed_samples[50], 5u);
}

TEST(KalmanCvPlugin, RefusesBadSwitches) {
    const Signal s = sample_signal(regular_times(3), ramp);
    for (const char* name : {"noise_model", "steady_state"}) {
        try {
            run_plugin(kId, s, with_bound(0.026, {{name, 0.5}}));
            ADD_FAILURE() << "expected an error for " << name;
        } catch (const PluginError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace estbench::test

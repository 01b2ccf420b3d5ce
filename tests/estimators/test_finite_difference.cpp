// finite_difference plugin, loaded through the host: exact on ramps (velocity) and parabolas
// (acceleration), with regular, irregular and gapped timestamps.
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

namespace estbench::test {
namespace {

constexpr const char* kId = "finite_difference";

double parabola_secant(double t1, double t0) { return 0.9 - 0.35 * (t1 + t0); }

TEST(FiniteDifferencePlugin, DeclaresItself) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 2u);
    EXPECT_TRUE(info.parameters.empty());
}

TEST(FiniteDifferencePlugin, VelocityExactOnRampAccelerationZero) {
    const Signal s = sample_signal(regular_times(200), ramp);
    const Trace out = run_plugin(kId, s, {});
    EXPECT_EQ(out.velocity[0][0], 0.0);
    EXPECT_EQ(out.acceleration[0][1], 0.0);
    for (std::size_t k = 1; k < s.samples(); ++k) {
        EXPECT_EQ(out.position[0][k], s.position_rad[0][k]);
        EXPECT_NEAR(out.velocity[0][k], 1.3, 1e-11) << "k = " << k;
        if (k >= 2) {
            EXPECT_NEAR(out.acceleration[0][k], 0.0, 1e-8) << "k = " << k;
        }
    }
}

TEST(FiniteDifferencePlugin, AccelerationExactOnParabolaVelocityIsTheSecant) {
    const Signal s = sample_signal(regular_times(200), parabola);
    const Trace out = run_plugin(kId, s, {});
    for (std::size_t k = 2; k < s.samples(); ++k) {
        EXPECT_NEAR(out.velocity[0][k], parabola_secant(s.time_s[k], s.time_s[k - 1]), 1e-11);
        EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << "k = " << k;
    }
}

TEST(FiniteDifferencePlugin, IrregularStepsUseActualTimes) {
    const Signal s = sample_signal(jittered_times(300, 0.4, 7), parabola);
    const Trace out = run_plugin(kId, s, {});
    for (std::size_t k = 2; k < s.samples(); ++k) {
        EXPECT_NEAR(out.velocity[0][k], parabola_secant(s.time_s[k], s.time_s[k - 1]), 1e-10);
        EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-7) << "k = " << k;
    }
}

TEST(FiniteDifferencePlugin, GapsUseActualTimes) {
    const Signal full = sample_signal(regular_times(100), parabola);
    const Signal s = drop_samples(full, {10, 11, 12, 40, 70, 71});
    const Trace out = run_plugin(kId, s, {});
    for (std::size_t k = 2; k < s.samples(); ++k) {
        EXPECT_NEAR(out.velocity[0][k], parabola_secant(s.time_s[k], s.time_s[k - 1]), 1e-10);
        EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-7) << "k = " << k;
    }
}

}  // namespace
}  // namespace estbench::test

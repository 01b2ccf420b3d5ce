// kalman_adaptive (the likelihood-weighted bank over the white-jerk density), through the
// host: exact on parabolas (every model of the bank is), weights that pick the true density
// on data drawn from one model, consistent variances there (NEES near 1), gaps and irregular
// steps, and bad parameters.
#include "estimators/kalman_family_checks.hpp"
#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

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
    for (const Signal* s : {&regular, &gaps}) {
        const Trace out = run_plugin(kId, *s, with_bound(0.026));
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

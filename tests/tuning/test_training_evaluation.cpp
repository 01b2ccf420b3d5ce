// The training objective is the scorer's own metric: joint_metric on the truth sampled at the
// log's times equals score_estimates' vel_rmse / acc_rmse / *_nrmse for the same estimates.
#include "scoring/scores.hpp"
#include "sensor/sine_truth.hpp"
#include "tuning/training_evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(TrainingEvaluation, JointMetricEqualsTheScorersMetric) {
    const KinematicSeries truth = testing::sine_truth({{0.3, 1.0, 0.2, 0.1}, {0.1, 2.5, 1.0, -0.4}}, 1000.0, 3.0);
    SensorModel sensor;
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.01;
    const TrainingLog log = make_training_log(truth, sensor, 100.0, 7);
    // Estimates: the truth plus a known, joint-dependent error pattern.
    KinematicSeries estimates;
    estimates.time_s = log.log.time_s;
    for (JointMatrix* m : {&estimates.position_rad, &estimates.velocity_rad_s, &estimates.acceleration_rad_s2})
        m->joint_count = 2;
    for (std::size_t k = 0; k < log.log.sample_count(); ++k)
        for (std::size_t j = 0; j < 2; ++j) {
            const double e = 0.05 * std::sin(0.37 * static_cast<double>(k) + static_cast<double>(j));
            estimates.position_rad.data.push_back(log.log.position_rad.at(k, j));
            estimates.velocity_rad_s.data.push_back(log.truth_velocity_rad_s[k * 2 + j] + e);
            estimates.acceleration_rad_s2.data.push_back(log.truth_acceleration_rad_s2[k * 2 + j] - 3.0 * e);
        }
    ScoringOptions options;
    options.warmup_samples = 4;
    options.warmup_s = 0.5;
    options.delay_search_min_s = -0.02;
    options.delay_search_max_s = 0.1;
    const std::vector<JointScore> scores = score_estimates(truth, estimates, options);
    const auto v = joint_metric(log, estimates, 4, 0.5, TuningMetric::vel_rmse);
    const auto vn = joint_metric(log, estimates, 4, 0.5, TuningMetric::vel_nrmse);
    const auto a = joint_metric(log, estimates, 4, 0.5, TuningMetric::acc_rmse);
    const auto an = joint_metric(log, estimates, 4, 0.5, TuningMetric::acc_nrmse);
    for (std::size_t j = 0; j < 2; ++j) {
        EXPECT_NEAR(v[j], scores[j].vel_rmse, 1e-12 * scores[j].vel_rmse);
        EXPECT_NEAR(vn[j], scores[j].vel_nrmse, 1e-12 * scores[j].vel_nrmse);
        EXPECT_NEAR(a[j], scores[j].acc_rmse, 1e-12 * scores[j].acc_rmse);
        EXPECT_NEAR(an[j], scores[j].acc_nrmse, 1e-12 * scores[j].acc_nrmse);
    }
}

TEST(TrainingEvaluation, TheLogIsTheSensorsSeededLog) {
    const KinematicSeries truth = testing::sine_truth({{0.3, 1.0, 0.0, 0.0}}, 1000.0, 1.0);
    SensorModel sensor;
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.01;
    const TrainingLog a = make_training_log(truth, sensor, 50.0, 3);
    const PositionLog b = measure(truth, sensor, 50.0, 3);
    EXPECT_EQ(a.log.time_s, b.time_s);
    EXPECT_EQ(a.log.position_rad.data, b.position_rad.data);
    ASSERT_EQ(a.truth_velocity_rad_s.size(), b.sample_count());
    for (std::size_t k = 0; k < b.sample_count(); ++k)  // sampled on report times: the reports
        EXPECT_EQ(a.truth_velocity_rad_s[k], truth.velocity_rad_s.at(k * 20, 0));
}

}  // namespace
}  // namespace estbench

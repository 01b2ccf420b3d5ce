// Precision metrics (RMSE, NRMSE, maximum absolute error), warm-up exclusion, and the inputs
// the scoring refuses.
#include "scoring/scores.hpp"
#include "scoring/synthetic_estimates.hpp"
#include "sensor/portable_random.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

using testing::Sine;
using testing::synthetic_estimates;

struct PrecisionCase : ::testing::Test {
    std::vector<Sine> sines = testing::six_sines();
    KinematicSeries truth = testing::sine_truth(sines, 10000.0, 6.0);
    std::vector<double> times = testing::sample_times(500.0, 6.0);
};

TEST_F(PrecisionCase, KnownAdditiveNoiseGivesItsRmseAndMaximum) {
    PortableRandom random(21, 0);
    std::vector<double> v_noise(times.size() * 6), a_noise(times.size() * 6);
    for (double& n : v_noise) n = 0.02 * random.standard_normal();
    for (double& n : a_noise) n = 3.0 * random.uniform_symmetric();
    const KinematicSeries estimates = synthetic_estimates(
        times, 6,
        [&](std::size_t j, std::size_t k, double t) {
            return sines[j].at(t, 1) + v_noise[k * 6 + j];
        },
        [&](std::size_t j, std::size_t k, double t) {
            return sines[j].at(t, 2) + a_noise[k * 6 + j];
        });
    const auto scores = score_estimates(truth, estimates, {});
    ASSERT_EQ(scores.size(), 6u);
    for (std::size_t j = 0; j < 6; ++j) {
        double v2 = 0, a2 = 0, v_max = 0, a_max = 0, truth_v2 = 0, truth_a2 = 0;
        for (std::size_t k = 0; k < times.size(); ++k) {
            v2 += v_noise[k * 6 + j] * v_noise[k * 6 + j];
            a2 += a_noise[k * 6 + j] * a_noise[k * 6 + j];
            v_max = std::max(v_max, std::abs(v_noise[k * 6 + j]));
            a_max = std::max(a_max, std::abs(a_noise[k * 6 + j]));
            truth_v2 += std::pow(sines[j].at(times[k], 1), 2);
            truth_a2 += std::pow(sines[j].at(times[k], 2), 2);
        }
        const double n = static_cast<double>(times.size());
        EXPECT_NEAR(scores[j].vel_rmse, std::sqrt(v2 / n), 1e-12 * std::sqrt(v2 / n));
        EXPECT_NEAR(scores[j].acc_rmse, std::sqrt(a2 / n), 1e-12 * std::sqrt(a2 / n));
        EXPECT_NEAR(scores[j].vel_max_abs, v_max, 1e-14);
        EXPECT_NEAR(scores[j].acc_max_abs, a_max, 1e-13);
        EXPECT_NEAR(scores[j].vel_nrmse, std::sqrt(v2 / truth_v2), 1e-11);
        EXPECT_NEAR(scores[j].acc_nrmse, std::sqrt(a2 / truth_a2), 1e-11);
        // No variances reported: no consistency metrics.
        EXPECT_TRUE(std::isnan(scores[j].vel_within_3sigma));
        EXPECT_TRUE(std::isnan(scores[j].vel_nees));
        EXPECT_TRUE(std::isnan(scores[j].acc_within_3sigma));
    }
}

TEST_F(PrecisionCase, PerfectEstimatesScoreZeroOnAndBetweenReportTimes) {
    std::vector<double> jittered;
    PortableRandom random(2, 0);
    for (int k = 1; k < 3000; ++k)
        jittered.push_back(k / 500.0 + 9e-4 * random.uniform_symmetric());
    for (const auto& at : {times, jittered}) {
        const KinematicSeries estimates = synthetic_estimates(
            at, 6, [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 1); },
            [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 2); });
        const auto scores = score_estimates(truth, estimates, {});
        for (std::size_t j = 0; j < 6; ++j) {
            EXPECT_LT(scores[j].vel_rmse, 1e-10) << j;
            EXPECT_LT(scores[j].acc_rmse, 1e-5) << j;
            EXPECT_NEAR(scores[j].vel_delay_s, 0.0, 1e-8) << j;
        }
    }
}

TEST_F(PrecisionCase, WarmUpIsExcludedExactly) {
    // Exact estimates, except 100 rad/s errors in the first 10 samples and 50 rad/s before 1 s.
    const KinematicSeries estimates = synthetic_estimates(
        times, 6,
        [&](std::size_t j, std::size_t k, double t) {
            return sines[j].at(t, 1) + (k < 10 ? 100.0 : t < 1.0 ? 50.0 : 0.0);
        },
        [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 2); });
    ScoringOptions both;
    both.warmup_samples = 10;
    both.warmup_s = 1.0;
    for (const JointScore& s : score_estimates(truth, estimates, both)) {
        EXPECT_EQ(s.vel_rmse, 0.0);
        EXPECT_EQ(s.vel_max_abs, 0.0);
    }
    ScoringOptions samples_only;
    samples_only.warmup_samples = 10;
    // Scored: samples 10 .. n-1; those before 1 s (k = 10 .. 499) carry 50.
    const double n = static_cast<double>(times.size() - 10);
    for (const JointScore& s : score_estimates(truth, estimates, samples_only)) {
        EXPECT_NEAR(s.vel_rmse, std::sqrt(490.0 * 2500.0 / n), 1e-9);
        EXPECT_NEAR(s.vel_max_abs, 50.0, 1e-9);
    }
    ScoringOptions everything;
    everything.warmup_samples = times.size();
    for (const JointScore& s : score_estimates(truth, estimates, everything)) {
        EXPECT_TRUE(std::isnan(s.vel_rmse));
        EXPECT_TRUE(std::isnan(s.vel_delay_s));
        EXPECT_TRUE(std::isnan(s.acc_max_abs));
    }
}

TEST_F(PrecisionCase, EstimatesWithoutAccelerationScoreVelocityOnly) {
    KinematicSeries estimates = synthetic_estimates(
        times, 6, [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 1) + 0.5; },
        [](std::size_t, std::size_t, double) { return 0.0; });
    estimates.acceleration_rad_s2.data.clear();
    for (const JointScore& s : score_estimates(truth, estimates, {})) {
        EXPECT_NEAR(s.vel_rmse, 0.5, 1e-12);
        EXPECT_TRUE(std::isnan(s.acc_rmse));
        EXPECT_TRUE(std::isnan(s.acc_delay_s));
    }
}

TEST_F(PrecisionCase, ATruthAtRestHasNoNormalizedError) {
    const KinematicSeries still = testing::sine_truth({Sine{0.0, 1.0, 0.0, 0.3}}, 1000.0, 2.0);
    const KinematicSeries estimates = synthetic_estimates(
        testing::sample_times(100.0, 2.0), 1, [](std::size_t, std::size_t, double) { return 0.1; },
        [](std::size_t, std::size_t, double) { return 0.0; });
    const auto scores = score_estimates(still, estimates, {});
    EXPECT_NEAR(scores[0].vel_rmse, 0.1, 1e-15);
    EXPECT_TRUE(std::isnan(scores[0].vel_nrmse));
}

TEST_F(PrecisionCase, ANonFiniteEstimateMakesItsJointsMetricsNaN) {
    KinematicSeries estimates = synthetic_estimates(
        times, 6, [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 1); },
        [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 2); });
    estimates.velocity_rad_s.data[1000 * 6 + 2] = std::nan("");  // t = 2 s, in the delay window
    const auto scores = score_estimates(truth, estimates, {});
    EXPECT_TRUE(std::isnan(scores[2].vel_rmse));
    EXPECT_TRUE(std::isnan(scores[2].vel_max_abs));
    EXPECT_TRUE(std::isnan(scores[2].vel_delay_s));
    EXPECT_TRUE(std::isnan(scores[2].vel_jitter));
    EXPECT_LT(scores[2].acc_rmse, 1e-5);   // the joint's other quantity is unaffected
    EXPECT_LT(scores[1].vel_rmse, 1e-10);  // and so are the other joints
}

TEST_F(PrecisionCase, RefusesEstimatesItCannotScore) {
    const auto make = [&](const std::vector<double>& at, std::size_t joints) {
        return synthetic_estimates(
            at, joints, [](std::size_t, std::size_t, double) { return 0.0; },
            [](std::size_t, std::size_t, double) { return 0.0; });
    };
    EXPECT_THROW(score_estimates(truth, make(times, 5), {}), ScoringError);
    EXPECT_THROW(score_estimates(truth, make({0.1, 0.3, 0.2}, 6), {}), ScoringError);
    EXPECT_THROW(score_estimates(truth, make({0.1, 6.5}, 6), {}), ScoringError);
    EXPECT_THROW(score_estimates(truth, make({-0.1, 0.5}, 6), {}), ScoringError);
    KinematicSeries short_velocity = make(times, 6);
    short_velocity.velocity_rad_s.data.pop_back();
    EXPECT_THROW(score_estimates(truth, short_velocity, {}), ScoringError);
    KinematicSeries one_report = testing::sine_truth(sines, 10000.0, 0.0);
    EXPECT_THROW(score_estimates(one_report, make({0.0}, 6), {}), ScoringError);
    try {
        score_estimates(truth, make({0.1, 0.3, 0.2}, 6), {});
    } catch (const ScoringError& e) {
        EXPECT_NE(std::string(e.what()).find("not strictly increasing at estimate 2"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace estbench

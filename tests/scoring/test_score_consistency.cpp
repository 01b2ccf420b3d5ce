// Consistency metrics for estimators that report variances: the share of errors within 3 sigma
// (0.9973 for Gaussian errors) and the mean normalized error squared (1 when the variances are
// right, 4 when they claim half the true sigma).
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

struct ConsistencyCase : ::testing::Test {
    std::vector<Sine> sines = {Sine{1.0, 0.5, 0.0, 0.0}, Sine{0.4, 1.2, 0.5, 0.1}};
    KinematicSeries truth = testing::sine_truth(sines, 10000.0, 10.0);
    std::vector<double> times = testing::sample_times(10000.0, 10.0);
    std::vector<double> sigma, z_velocity, z_acceleration;

    void SetUp() override {
        PortableRandom random(31, 0);
        for (std::size_t k = 0; k < times.size() * 2; ++k) {
            sigma.push_back(0.01 * (1.5 + std::sin(0.001 * k)));  // varies over the run
            z_velocity.push_back(random.standard_normal());
            z_acceleration.push_back(random.standard_normal());
        }
    }

    // Errors sigma_k z_k; reported standard deviation sigma_k * claimed_ratio.
    KinematicSeries estimates(double claimed_ratio) const {
        KinematicSeries e = synthetic_estimates(
            times, 2,
            [&](std::size_t j, std::size_t k, double t) {
                return sines[j].at(t, 1) + sigma[2 * k + j] * z_velocity[2 * k + j];
            },
            [&](std::size_t j, std::size_t k, double t) {
                return sines[j].at(t, 2) + 10.0 * sigma[2 * k + j] * z_acceleration[2 * k + j];
            });
        e.position_variance.joint_count = e.velocity_variance.joint_count =
            e.acceleration_variance.joint_count = 2;
        for (std::size_t i = 0; i < sigma.size(); ++i) {
            const double s = sigma[i] * claimed_ratio;
            e.position_variance.data.push_back(1.0);
            e.velocity_variance.data.push_back(s * s);
            e.acceleration_variance.data.push_back(100.0 * s * s);
        }
        return e;
    }
};

TEST_F(ConsistencyCase, HonestGaussianVariancesGiveThreeSigmaShareAndUnitNees) {
    const auto scores = score_estimates(truth, estimates(1.0), {});
    const double n = static_cast<double>(times.size());
    const double p3 = 0.997300203937;
    for (const JointScore& s : scores) {
        // 5 standard errors: binomial for the share, sqrt(2/n) for the mean of z^2.
        EXPECT_NEAR(s.vel_within_3sigma, p3, 5.0 * std::sqrt(p3 * (1 - p3) / n));
        EXPECT_NEAR(s.acc_within_3sigma, p3, 5.0 * std::sqrt(p3 * (1 - p3) / n));
        EXPECT_NEAR(s.vel_nees, 1.0, 5.0 * std::sqrt(2.0 / n));
        EXPECT_NEAR(s.acc_nees, 1.0, 5.0 * std::sqrt(2.0 / n));
    }
}

TEST_F(ConsistencyCase, OverconfidentVariancesShowAsNeesAboveOne) {
    const auto scores = score_estimates(truth, estimates(0.5), {});
    const double n = static_cast<double>(times.size());
    const double p = 0.866385597462;  // P(|z| <= 1.5)
    for (const JointScore& s : scores) {
        EXPECT_NEAR(s.vel_within_3sigma, p, 5.0 * std::sqrt(p * (1 - p) / n));
        EXPECT_NEAR(s.vel_nees, 4.0, 5.0 * 4.0 * std::sqrt(2.0 / n));
    }
}

TEST_F(ConsistencyCase, ZeroVarianceIsConsistentOnlyWithAnExactEstimate) {
    KinematicSeries e = estimates(1.0);
    for (std::size_t k = 0; k < times.size(); ++k) {
        e.velocity_variance.data[2 * k] = 0.0;                        // joint 0 claims certainty
        e.velocity_rad_s.data[2 * k + 1] = sines[1].at(times[k], 1);  // joint 1 exact ...
        e.velocity_variance.data[2 * k + 1] = 0.0;                    // ... and certain
    }
    const auto scores = score_estimates(truth, e, {});
    EXPECT_TRUE(std::isinf(scores[0].vel_nees));
    EXPECT_LT(scores[0].vel_within_3sigma, 1e-3);
    EXPECT_EQ(scores[1].vel_within_3sigma, 1.0);
    EXPECT_LT(scores[1].vel_nees, 1e-20);
}

}  // namespace
}  // namespace estbench

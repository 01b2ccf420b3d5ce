// score_estimates with a prepared ScoringTruth (built once, as a matrix cell does for all its
// runs) gives the very same scores, bit for bit, as with the raw truth, for several estimate
// series scored one after another against the one prepared truth.
#include "scoring/scores.hpp"
#include "scoring/scoring_truth.hpp"
#include "scoring/synthetic_estimates.hpp"
#include "sensor/portable_random.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace estbench {
namespace {

using testing::Sine;

// Equal bits, so that NaN equals NaN and -0 differs from 0.
void expect_same(double a, double b, const char* what) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << what;
}

TEST(ScorePreparedTruth, SharedPreparedTruthGivesTheSameScoresAsTheRawTruth) {
    const std::vector<Sine> sines = testing::six_sines();
    const KinematicSeries truth = testing::sine_truth(sines, 10000.0, 10.55);
    const ScoringTruth prepared(truth);
    PortableRandom random(7, 0);
    for (double rate : {50.0, 1000.0, 10000.0}) {
        const std::vector<double> times = testing::sample_times(rate, 10.55);
        std::vector<double> noise(times.size() * sines.size());
        for (double& n : noise) n = 0.01 * random.standard_normal();
        const KinematicSeries estimates = testing::synthetic_estimates(
            times, sines.size(),
            [&](std::size_t j, std::size_t k, double t) {
                return sines[j].at(t - 0.013, 1) + noise[k * sines.size() + j];
            },
            [&](std::size_t j, std::size_t k, double t) {
                return sines[j].at(t - 0.02, 2) + 10.0 * noise[k * sines.size() + j];
            });
        const auto raw = score_estimates(truth, estimates, {});
        const auto shared = score_estimates(prepared, estimates, {});
        ASSERT_EQ(raw.size(), shared.size());
        for (std::size_t j = 0; j < raw.size(); ++j) {
            expect_same(raw[j].vel_rmse, shared[j].vel_rmse, "vel_rmse");
            expect_same(raw[j].acc_rmse, shared[j].acc_rmse, "acc_rmse");
            expect_same(raw[j].vel_max_abs, shared[j].vel_max_abs, "vel_max_abs");
            expect_same(raw[j].vel_delay_s, shared[j].vel_delay_s, "vel_delay_s");
            expect_same(raw[j].acc_delay_s, shared[j].acc_delay_s, "acc_delay_s");
            expect_same(raw[j].vel_jitter, shared[j].vel_jitter, "vel_jitter");
            expect_same(raw[j].acc_jitter, shared[j].acc_jitter, "acc_jitter");
            EXPECT_NEAR(shared[j].vel_delay_s, 0.013, 1e-3) << "joint " << j << " at " << rate;
        }
    }
}

}  // namespace
}  // namespace estbench

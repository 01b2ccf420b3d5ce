// A tuning job's pure parts: how training scenarios' values combine into an objective (the
// scale-free geometric mean, and the arithmetic mean of the earlier protocol), and the
// objectives of search and transfer jobs.
#include "tuning/tuning_job.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(CombineScenarios, GeometricMeanIsScaleFree) {
    EXPECT_DOUBLE_EQ(combine_scenarios({0.1, 1.0, 10.0}, false, ScenarioMean::geometric), 1.0);
    EXPECT_DOUBLE_EQ(combine_scenarios({2.0, 8.0}, false, ScenarioMean::geometric), 4.0);
    // Scaling one scenario by c scales the value by c^(1/S): the order of two points is kept.
    const double a = combine_scenarios({0.02, 0.5}, false, ScenarioMean::geometric);
    const double b = combine_scenarios({0.03, 0.4}, false, ScenarioMean::geometric);
    const double a10 = combine_scenarios({0.2, 0.5}, false, ScenarioMean::geometric);
    const double b10 = combine_scenarios({0.3, 0.4}, false, ScenarioMean::geometric);
    EXPECT_NEAR(a10 / a, std::sqrt(10.0), 1e-12);
    EXPECT_EQ(a < b, a10 < b10);
    // Point a is 1.5x better than b on the small scenario and 1.25x worse on the large one: the
    // geometric mean prefers a (0.1 against 0.1095), the arithmetic mean b (0.26 against 0.215).
    EXPECT_LT(a, b);
    EXPECT_GT(combine_scenarios({0.02, 0.5}, false, ScenarioMean::arithmetic),
              combine_scenarios({0.03, 0.4}, false, ScenarioMean::arithmetic));
}

TEST(CombineScenarios, ArithmeticMeanIsThePlainMean) {
    EXPECT_DOUBLE_EQ(combine_scenarios({1.0, 2.0, 6.0}, false, ScenarioMean::arithmetic), 3.0);
}

TEST(CombineScenarios, AFailedScenarioFailsAGeometricPointAndNothingIsAFailure) {
    EXPECT_EQ(combine_scenarios({0.1, kFailedObjective}, true, ScenarioMean::geometric), kFailedObjective);
    EXPECT_EQ(combine_scenarios({}, false, ScenarioMean::geometric), kFailedObjective);
    EXPECT_GE(combine_scenarios({0.1, kFailedObjective}, true, ScenarioMean::arithmetic), kFailedObjective / 2);
}

TEST(TransferObjectives, NamesGiveProtocolAndSource) {
    EXPECT_EQ(transfer_protocol("lo_sensor:jaco2_encoder"), "lo_sensor");
    EXPECT_EQ(transfer_source("lo_sensor:jaco2_encoder"), "jaco2_encoder");
    EXPECT_EQ(transfer_protocol("lo_rate:1000"), "lo_rate");
    EXPECT_EQ(transfer_source("lo_rate:1000"), "1000");
    EXPECT_EQ(transfer_protocol("loso:chirp"), "");
    EXPECT_EQ(transfer_protocol("all"), "");
}

TEST(TransferObjectives, ATransferJobTrainsOnEveryScenarioOfItsSourceAndScoresEach) {
    std::vector<Scenario> scenarios(3);
    TuningSpec spec;
    TuningJob job;
    job.transferred = {ChosenConfiguration{"lo_sensor:enc", {0.1}, "q=0.1", 0.5, 24, "", ""},
                       ChosenConfiguration{"lo_rate:100", {0.2}, "q=0.2", 0.6, 24, "", ""}};
    const auto objectives = job_objectives(scenarios, spec, job);
    ASSERT_EQ(objectives.size(), 2u);
    EXPECT_EQ(objectives[0].protocol, "lo_sensor");
    EXPECT_EQ(objectives[1].protocol, "lo_rate");
    EXPECT_EQ(objectives[1].scored_scenarios, (std::vector<std::size_t>{0, 1, 2}));
    // A search job's objectives: all, self per scenario, loso per scenario.
    EXPECT_EQ(job_objectives(scenarios, spec, TuningJob{}).size(), 7u);
}

}  // namespace
}  // namespace estbench

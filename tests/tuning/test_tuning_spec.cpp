// The matrix's tuning section: values read, defaults, and clear errors -- above all, training
// and held-out seeds that overlap are refused.
#include "matrix/matrix_file.hpp"
#include "matrix/yaml_fields.hpp"
#include "support/scratch_dir.hpp"
#include "tuning/tuning_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace estbench {
namespace {

using testing::ScratchDir;

const std::string kHead = R"(name: m
scenarios: [)" + std::string(ESTBENCH_SOURCE_DIR) + R"(/tests/fixtures/matrix/short_toy.yaml]
rates_hz: [50]
truth_rate_hz: 1000
sensors:
  uniform: {noise: {kind: uniform, bound_rad: 0.01}}
seeds: {count: 6, first: 1}
estimators:
  - plugin: finite_difference
  - plugin: kalman
    parameters: {q: [0.01, 1]}
)";

std::string error_of(const ScratchDir& dir, const std::string& tuning) {
    const auto file = dir.write("m.yaml", kHead + tuning);
    try {
        load_tuning_spec(load_matrix(file));
    } catch (const MatrixError& e) {
        return e.what();
    }
    return "";
}

TEST(TuningSpec, ReadsEveryKey) {
    ScratchDir dir;
    const auto file = dir.write("m.yaml", kHead + R"(tuning:
  training_seeds: [101, 102]
  held_out_seeds: {count: 3, first: 4}
  objective: acc_nrmse
  across_scenarios: arithmetic
  budget: {global_evaluations: 7, local_evaluations: 5}
  widen_bounds: 0
  leave_one_scenario_out: false
  leave_one_sensor_out: false
  leave_one_rate_out: false
  estimators:
    kalman:
      search: {q: {low: 1.0e-6, high: 1.0e3, scale: log}}
      fixed: {r: 0.001}
    foaw_endfit:
      search: {window_max: {low: 2, high: 32, scale: integer}}
)");
    const TuningSpec spec = load_tuning_spec(load_matrix(file));
    EXPECT_TRUE(spec.present);
    EXPECT_EQ(spec.training_seeds, (std::vector<std::uint64_t>{101, 102}));
    EXPECT_EQ(spec.held_out_seeds, (std::vector<std::uint64_t>{4, 5, 6}));
    EXPECT_EQ(spec.metric, TuningMetric::acc_nrmse);
    EXPECT_EQ(spec.budget.global_evaluations, 7u);
    EXPECT_EQ(spec.budget.local_evaluations, 5u);
    EXPECT_FALSE(spec.leave_one_scenario_out);
    EXPECT_EQ(spec.scenario_mean, ScenarioMean::arithmetic);
    EXPECT_EQ(spec.max_widenings, 0u);
    EXPECT_FALSE(spec.leave_one_sensor_out);
    EXPECT_FALSE(spec.leave_one_rate_out);
    EXPECT_EQ(spec.plugins, (std::vector<std::string>{"finite_difference", "kalman", "foaw_endfit"}));
    const TuningOverride* kalman = spec.override_for("kalman");
    ASSERT_NE(kalman, nullptr);
    ASSERT_EQ(kalman->search.size(), 1u);
    EXPECT_EQ(kalman->search[0].range.scale, SearchScale::log);
    EXPECT_EQ(kalman->search[0].range.low, 1e-6);
    ASSERT_EQ(kalman->fixed.size(), 1u);
    EXPECT_EQ(kalman->fixed[0].value, 0.001);
}

TEST(TuningSpec, WithoutTheSectionTheFirstThirdOfTheSeedsTrains) {
    ScratchDir dir;
    const TuningSpec spec = load_tuning_spec(load_matrix(dir.write("m.yaml", kHead)));
    EXPECT_FALSE(spec.present);
    EXPECT_EQ(spec.training_seeds, (std::vector<std::uint64_t>{1, 2}));
    EXPECT_EQ(spec.held_out_seeds, (std::vector<std::uint64_t>{3, 4, 5, 6}));
    EXPECT_EQ(spec.metric, TuningMetric::vel_rmse);
    // The protocol of issue 25: scale-free, ranges that widen, every transfer scored.
    EXPECT_EQ(spec.scenario_mean, ScenarioMean::geometric);
    EXPECT_EQ(spec.max_widenings, 2u);
    EXPECT_TRUE(spec.leave_one_sensor_out);
    EXPECT_TRUE(spec.leave_one_rate_out);
}

TEST(TuningSpec, OverlappingSeedsAreRefused) {
    ScratchDir dir;
    const std::string e = error_of(dir, "tuning:\n  training_seeds: [1, 2]\n  held_out_seeds: [2, 3]\n");
    EXPECT_NE(e.find("m.yaml:13: tuning"), std::string::npos) << e;
    EXPECT_NE(e.find("seed 2 is both a training seed and a held-out seed"), std::string::npos) << e;
}

TEST(TuningSpec, AllSeedsTrainingLeavesNothingToScoreAndIsRefused) {
    ScratchDir dir;
    const std::string e = error_of(dir, "tuning:\n  training_seeds: {count: 6, first: 1}\n");
    EXPECT_NE(e.find("no held-out seeds"), std::string::npos) << e;
}

TEST(TuningSpec, BadValuesNameTheirKey) {
    ScratchDir dir;
    EXPECT_NE(error_of(dir, "tuning:\n  objective: speed\n").find("tuning.objective: expected one of"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  budget: {global_evaluations: 0}\n").find("tuning.budget.global_evaluations"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  estimators:\n    kalman:\n      search: {q: {low: 0, high: 1, scale: log}}\n")
                  .find("expected low > 0 for a log scale"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  estimators:\n    kalman:\n      search: {q: {low: 2, high: 1}}\n")
                  .find("expected low < high"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  colour: red\n").find("unknown key"), std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  across_scenarios: median\n")
                  .find("tuning.across_scenarios: expected geometric or arithmetic; got 'median'"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  widen_bounds: 11\n").find("tuning.widen_bounds: expected 0 to 10"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  leave_one_rate_out: maybe\n").find("tuning.leave_one_rate_out: expected true or false"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "tuning:\n  estimators:\n    kalman:\n      search: {q: {low: 1, high: 2}}\n      fixed: {q: 1}\n")
                  .find("both searched and fixed"),
              std::string::npos);
}

TEST(TuningSpec, TheDefaultMatrixTrainsOnSeedsItNeverScores) {
    const Matrix matrix = load_matrix(std::string(ESTBENCH_SOURCE_DIR) + "/scenarios/default_matrix.yaml");
    const TuningSpec spec = load_tuning_spec(matrix);
    EXPECT_TRUE(spec.present);
    EXPECT_EQ(spec.held_out_seeds, matrix.seeds);  // the leaderboard's own seeds
    for (std::uint64_t seed : spec.training_seeds)
        EXPECT_EQ(std::count(matrix.seeds.begin(), matrix.seeds.end(), seed), 0) << seed;
    std::set<std::string> named;  // every plugin of the sweeps is tuned, once
    for (const EstimatorSweep& sweep : matrix.estimators) named.insert(sweep.plugin_id);
    EXPECT_EQ(spec.plugins.size(), named.size());
}

}  // namespace
}  // namespace estbench

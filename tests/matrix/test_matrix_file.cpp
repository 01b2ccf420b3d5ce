// The matrix file reader: every key, its defaults, and errors that name file, line and key.
#include "matrix/matrix_file.hpp"
#include "matrix/yaml_fields.hpp"
#include "matrix_test_files.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace estbench {
namespace {

using test::minimal_matrix;
using test::write_matrix_file;

std::string error_of(const std::string& text) {
    const auto file = write_matrix_file("bad.yaml", text);
    try {
        load_matrix(file);
    } catch (const MatrixError& e) {
        return e.what();
    }
    return "no error";
}

TEST(MatrixFile, ReadsEveryKey) {
    const auto file = write_matrix_file("full.yaml",
                                        "name: full\n"
                                        "scenarios: [toy.yaml, ../other/pick.yaml]\n"
                                        "rates_hz: [50, 1000]\n"
                                        "truth_rate_hz: 2000\n"
                                        "sensors:\n"
                                        "  paper:\n"
                                        "    noise: {kind: uniform, bound_rad: 0.026}\n"
                                        "  encoder:\n"
                                        "    quantization: {counts_per_turn: 3686400}\n"
                                        "seeds: {count: 3, first: 10}\n"
                                        "estimators:\n"
                                        "  - plugin: finite_difference\n"
                                        "  - plugin: kalman\n"
                                        "    parameters: {q: [0.01, 1], continuous: 0}\n"
                                        "scoring: {warmup_s: 0.5, delay_search_min_s: -0.1, delay_search_max_s: 0.3}\n"
                                        "limits: {timeout_s: 7.5}\n"
                                        "keep: {scenarios: [toy], rates_hz: [50], sensors: [paper], seeds: [10], window_s: [0.5, 1.5]}\n");
    const Matrix m = load_matrix(file);
    EXPECT_EQ(m.name, "full");
    ASSERT_EQ(m.scenario_files.size(), 2u);
    EXPECT_EQ(m.scenario_files[0], (file.parent_path() / "toy.yaml").lexically_normal());
    EXPECT_EQ(m.scenario_files[1], (file.parent_path() / "../other/pick.yaml").lexically_normal());
    EXPECT_EQ(m.rates_hz, (std::vector<double>{50, 1000}));
    EXPECT_EQ(m.truth_rate_hz, 2000);
    ASSERT_EQ(m.sensors.size(), 2u);
    EXPECT_EQ(m.sensors[0].name, "paper");
    EXPECT_EQ(m.sensors[0].noise, NoiseKind::uniform);
    EXPECT_EQ(m.sensors[0].noise_bound_rad, 0.026);
    EXPECT_EQ(m.sensors[1].name, "encoder");
    ASSERT_EQ(m.sensors[1].quantization_step_rad.size(), 1u);
    EXPECT_DOUBLE_EQ(m.sensors[1].quantization_step_rad[0], 2 * std::numbers::pi / 3686400);
    EXPECT_EQ(m.seeds, (std::vector<std::uint64_t>{10, 11, 12}));
    ASSERT_EQ(m.estimators.size(), 2u);
    EXPECT_EQ(m.estimators[0].plugin_id, "finite_difference");
    EXPECT_TRUE(m.estimators[0].parameters.empty());
    ASSERT_EQ(m.estimators[1].parameters.size(), 2u);
    EXPECT_EQ(m.estimators[1].parameters[0].name, "q");
    EXPECT_EQ(m.estimators[1].parameters[0].values, (std::vector<double>{0.01, 1}));
    EXPECT_EQ(m.estimators[1].parameters[1].name, "continuous");
    EXPECT_EQ(m.estimators[1].parameters[1].values, (std::vector<double>{0}));
    EXPECT_EQ(m.scoring.warmup_s, 0.5);
    EXPECT_EQ(m.scoring.delay_search_min_s, -0.1);
    EXPECT_EQ(m.scoring.delay_search_max_s, 0.3);
    EXPECT_EQ(m.timeout_s, 7.5);
    EXPECT_EQ(*m.keep.scenarios, (std::vector<std::string>{"toy"}));
    EXPECT_EQ(*m.keep.rates_hz, (std::vector<double>{50}));
    EXPECT_EQ(*m.keep.seeds, (std::vector<std::uint64_t>{10}));
    EXPECT_EQ(m.keep.window_begin_s, 0.5);
    EXPECT_EQ(m.keep.window_end_s, 1.5);
    EXPECT_EQ(m.sha256.size(), 64u);
}

TEST(MatrixFile, Defaults) {
    const Matrix m = load_matrix(write_matrix_file("minimal.yaml", minimal_matrix()));
    EXPECT_EQ(m.truth_rate_hz, 10000.0);
    EXPECT_EQ(m.scoring.warmup_s, 0.0);
    EXPECT_EQ(m.scoring.delay_search_min_s, -0.05);
    EXPECT_EQ(m.scoring.delay_search_max_s, 0.5);
    EXPECT_EQ(m.timeout_s, 120.0);
    EXPECT_FALSE(m.keep.keep_nothing);
    EXPECT_FALSE(m.keep.scenarios || m.keep.rates_hz || m.keep.sensors || m.keep.seeds);
    EXPECT_EQ(m.keep.window_begin_s, 0.0);
    EXPECT_EQ(m.keep.window_end_s, 2.5);
    EXPECT_TRUE(load_matrix(write_matrix_file("none.yaml", minimal_matrix("keep: none\n"))).keep.keep_nothing);
}

TEST(MatrixFile, UnknownKeyNamesFileLineAndKey) {
    const std::string error = error_of(minimal_matrix("    parameter: {q: 1}\n"));
    EXPECT_NE(error.find("bad.yaml:10: estimators[0].parameter: unknown key"), std::string::npos) << error;
    const std::string top = error_of(minimal_matrix("seed: 3\n"));
    EXPECT_NE(top.find("bad.yaml:10: seed: unknown key"), std::string::npos) << top;
}

TEST(MatrixFile, WrongValuesNameTheirKey) {
    EXPECT_NE(error_of("name: x\nscenarios: [a.yaml]\nrates_hz: [50, -3]\n").find(
                  ":3: rates_hz[1]: expected a positive number"),
              std::string::npos);
    EXPECT_NE(error_of(minimal_matrix("    parameters: {q: [1, fast]}\n")).find(
                  ":10: estimators[0].parameters.q[1]: expected a finite number, got 'fast'"),
              std::string::npos);
    EXPECT_NE(error_of(minimal_matrix("limits: {timeout_s: 0}\n")).find(":10: limits.timeout_s: expected a positive"),
              std::string::npos);
    EXPECT_NE(error_of(minimal_matrix("keep: {window_s: [2, 1]}\n")).find("keep.window_s: expected t_begin_s < t_end_s"),
              std::string::npos);
    EXPECT_NE(error_of(minimal_matrix("scoring: {delay_search_min_s: 0.2, delay_search_max_s: 0.1}\n"))
                  .find("scoring: expected delay_search_min_s < delay_search_max_s"),
              std::string::npos);
}

TEST(MatrixFile, MissingKeysAndDuplicates) {
    EXPECT_NE(error_of("name: x\n").find("scenarios: missing"), std::string::npos);
    EXPECT_NE(error_of("name: x\nscenarios: [a.yaml, a.yaml]\n").find("scenarios[1]: scenario file listed twice"),
              std::string::npos);
    const std::string seeds = error_of(
        "name: x\nscenarios: [a.yaml]\nrates_hz: [50]\nsensors: {p: {noise: none}}\nseeds: [1, 1]\n");
    EXPECT_NE(seeds.find(":5: seeds[1]: seed listed twice"), std::string::npos) << seeds;
    EXPECT_NE(error_of(minimal_matrix("    parameters: {q: [1, 1]}\n")).find("a value is listed twice"),
              std::string::npos);
}

TEST(MatrixFile, SensorErrorsComeFromTheSensorReader) {
    const std::string error = error_of(
        "name: x\nscenarios: [a.yaml]\nrates_hz: [50]\nsensors:\n  p:\n    noise: {kind: uniform, bond_rad: 1}\n");
    EXPECT_NE(error.find("sensors.p"), std::string::npos) << error;
    EXPECT_NE(error.find("bond_rad"), std::string::npos) << error;
}

TEST(MatrixFile, RatesMustDivideTheTruthRateUnlessTheSensorInterpolates) {
    const std::string error = error_of(minimal_matrix("truth_rate_hz: 130\n"));
    EXPECT_NE(error.find("rates_hz[0]: rate 50 Hz does not divide truth_rate_hz = 130 Hz"), std::string::npos)
        << error;
    const auto file = write_matrix_file(
        "interpolated.yaml",
        "name: x\nscenarios: [a.yaml]\nrates_hz: [50]\ntruth_rate_hz: 130\n"
        "sensors: {p: {noise: none, interpolate_truth: true}}\nseeds: [1]\nestimators: [{plugin: kalman}]\n");
    EXPECT_NO_THROW(load_matrix(file));
}

TEST(MatrixFile, BadYamlAndMissingFile) {
    EXPECT_NE(error_of("name: [unclosed\n").find("not valid YAML"), std::string::npos);
    try {
        load_matrix("/nonexistent/matrix.yaml");
        FAIL();
    } catch (const MatrixError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/matrix.yaml: cannot open"), std::string::npos);
    }
}

}  // namespace
}  // namespace estbench

// Expansion of a matrix: parameter sweeps as a cartesian product, cells in a fixed order,
// keep filters.
#include "matrix/expansion.hpp"
#include "matrix/yaml_fields.hpp"
#include "matrix_test_files.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

TEST(MatrixExpansion, SweepsAreACartesianProductLastParameterFastest) {
    const Matrix m = load_matrix(test::write_matrix_file(
        "sweep.yaml", test::minimal_matrix("    parameters: {q: [1, 2, 3], continuous: [0, 1]}\n"
                                           "  - plugin: finite_difference\n")));
    const auto configurations = expand_estimators(m);
    ASSERT_EQ(configurations.size(), 7u);
    const std::vector<std::pair<double, double>> expected{{1, 0}, {1, 1}, {2, 0}, {2, 1}, {3, 0}, {3, 1}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(configurations[i].plugin_id, "kalman");
        ASSERT_EQ(configurations[i].settings.size(), 2u);
        EXPECT_EQ(configurations[i].settings[0], (std::pair<std::string, double>{"q", expected[i].first}));
        EXPECT_EQ(configurations[i].settings[1],
                  (std::pair<std::string, double>{"continuous", expected[i].second}));
    }
    EXPECT_EQ(configurations[6].plugin_id, "finite_difference");
    EXPECT_TRUE(configurations[6].settings.empty());
    EXPECT_NE(configurations[0].where.find("estimators[0]"), std::string::npos);
}

TEST(MatrixExpansion, CellsAreScenarioMajorSeedFastest) {
    const Matrix m = load_matrix(test::write_matrix_file(
        "cells.yaml",
        "name: c\nscenarios: [a.yaml, b.yaml]\nrates_hz: [50, 100, 500]\n"
        "sensors: {p: {noise: none}, q: {noise: none}}\nseeds: {count: 2}\nestimators: [{plugin: k}]\n"));
    const auto cells = expand_cells(m);
    ASSERT_EQ(cells.size(), 2u * 3u * 2u * 2u);
    std::size_t i = 0;
    for (std::size_t s = 0; s < 2; ++s)
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t n = 0; n < 2; ++n)
                for (std::size_t k = 0; k < 2; ++k, ++i) {
                    EXPECT_EQ(cells[i].scenario, s);
                    EXPECT_EQ(cells[i].rate, r);
                    EXPECT_EQ(cells[i].sensor, n);
                    EXPECT_EQ(cells[i].seed, k);
                }
}

TEST(MatrixExpansion, KeepFiltersMatchEveryGivenField) {
    KeepRule keep;
    EXPECT_TRUE(keeps_estimates(keep, "toy", 50, "paper", 1));  // no filter: everything
    keep.rates_hz = std::vector<double>{50};
    keep.seeds = std::vector<std::uint64_t>{1};
    EXPECT_TRUE(keeps_estimates(keep, "toy", 50, "paper", 1));
    EXPECT_FALSE(keeps_estimates(keep, "toy", 100, "paper", 1));
    EXPECT_FALSE(keeps_estimates(keep, "toy", 50, "paper", 2));
    keep.scenarios = std::vector<std::string>{"pick"};
    EXPECT_FALSE(keeps_estimates(keep, "toy", 50, "paper", 1));
    keep = KeepRule{};
    keep.keep_nothing = true;
    EXPECT_FALSE(keeps_estimates(keep, "toy", 50, "paper", 1));
}

// A sensor that declares its rates has no cells at the others, and each skip is a note.
TEST(MatrixExpansion, ASensorsDeclaredRatesSkipTheOtherCombinationsWithANote) {
    const Matrix m = load_matrix(test::write_matrix_file(
        "rates.yaml",
        "name: r\nscenarios: [a.yaml]\nrates_hz: [50, 100, 500, 1000]\n"
        "sensors:\n  all: {noise: none}\n  ros:\n    stamp: {error_s: 0.001}\n    rates_hz: [50, 100, 1000]\n"
        "seeds: [1]\nestimators: [{plugin: k}]\n"));
    const auto cells = expand_cells(m);
    ASSERT_EQ(cells.size(), 4u + 3u);
    for (const CellKey& cell : cells)
        EXPECT_FALSE(cell.sensor == 1 && m.rates_hz[cell.rate] == 500.0) << "ros at 500 Hz";
    const std::vector<std::string> notes = skipped_combinations(m);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("sensor 'ros' skipped at 500 Hz: it declares rates_hz [50, 100, 1000]"), std::string::npos)
        << notes[0];
    EXPECT_NE(notes[0].find("rates.yaml:8: sensors.ros.rates_hz"), std::string::npos) << notes[0];
}

TEST(MatrixExpansion, ASensorWithNoneOfTheMatrixRatesIsAnError) {
    try {
        const auto file = test::write_matrix_file(
            "norates.yaml",
            "name: r\nscenarios: [a.yaml]\nrates_hz: [50]\nsensors:\n  ros:\n    rates_hz: [1000]\n"
            "seeds: [1]\nestimators: [{plugin: k}]\n");
        load_matrix(file);
        FAIL() << "expected an error";
    } catch (const MatrixError& e) {
        EXPECT_NE(std::string(e.what()).find("norates.yaml:6: sensors.ros.rates_hz: none of the sensor's rates"),
                  std::string::npos)
            << e.what();
    }
}

// A sensor's bad setting inside a matrix is placed by file, line and key.
TEST(MatrixExpansion, SensorErrorsInAMatrixAreMatrixErrorsWithTheirLine) {
    try {
        load_matrix(test::write_matrix_file(
            "badsensor.yaml",
            "name: r\nscenarios: [a.yaml]\nrates_hz: [50]\nsensors:\n  enc:\n    quantization: {counts_per_turn: 4096, rounding: up}\n"
            "seeds: [1]\nestimators: [{plugin: k}]\n"));
        FAIL() << "expected an error";
    } catch (const MatrixError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("badsensor.yaml:6: sensors.enc.quantization.rounding: expected one of nearest, truncate"),
                  std::string::npos)
            << message;
    }
}

}  // namespace
}  // namespace estbench

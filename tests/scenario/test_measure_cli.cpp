// `estbench measure`, end to end: the log's header and rows, dropped samples absent, the same
// seed giving the same bytes, the robot's encoder grid, and `estbench apply` reading the log.
#include "cli_run.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace estbench {
namespace {

using test::first_line;
using test::line_count;
using test::read_text;
using test::run_cli;

// A 1 kHz truth keeps these tests quick; the default is 10 kHz.
std::string measure_args(const std::filesystem::path& out, const std::string& extra) {
    return "measure " + test::shipped_scenario("periodic_toy").string() + " --rate 50 --truth-rate 1000 " + extra +
           " -o " + out.string();
}

TEST(MeasureCommand, WritesTheLogThatApplyReads) {
    const auto dir = test::test_output_dir("measure_cli");
    const auto log = dir / "measured.csv";
    const auto result = run_cli(measure_args(log, "--seed 3"), dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::string text = read_text(log);
    EXPECT_EQ(first_line(text), "t,q1,q2,q3,q4,q5,q6");
    EXPECT_EQ(line_count(text), 1u + 601u);  // 12 s at 50 Hz, both ends

    const auto estimates = dir / "estimates.csv";
    const auto applied = run_cli("apply finite_difference -i " + log.string() + " -o " + estimates.string(), dir);
    ASSERT_EQ(applied.exit_code, 0) << applied.output;
    EXPECT_EQ(line_count(read_text(estimates)), 1u + 601u);
}

TEST(MeasureCommand, SameSeedSameBytesOtherSeedOtherNoise) {
    const auto dir = test::test_output_dir("measure_cli_seed");
    const auto a = dir / "a.csv", b = dir / "b.csv", c = dir / "c.csv";
    ASSERT_EQ(run_cli(measure_args(a, "--seed 7"), dir).exit_code, 0);
    ASSERT_EQ(run_cli(measure_args(b, "--seed 7"), dir).exit_code, 0);
    ASSERT_EQ(run_cli(measure_args(c, "--seed 8"), dir).exit_code, 0);
    EXPECT_EQ(read_text(a), read_text(b));
    EXPECT_NE(read_text(a), read_text(c));
}

TEST(MeasureCommand, DroppedSamplesAreAbsent) {
    const auto dir = test::test_output_dir("measure_cli_drops");
    const auto log = dir / "dropped.csv";
    const auto result = run_cli(measure_args(log, "--seed 1 --drop-probability 0.2 --drop-burst 2"), dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::size_t rows = line_count(read_text(log)) - 1;
    // About 1 - 0.2 * 2 / (1 + 0.2) = 2/3 of the 601 instants are kept; far from all, far from none.
    EXPECT_LT(rows, 500u);
    EXPECT_GT(rows, 300u);
}

TEST(MeasureCommand, RobotEncoderPutsEverySampleOnTheGrid) {
    const auto dir = test::test_output_dir("measure_cli_encoder");
    const auto log = dir / "encoder.csv";
    const auto result = run_cli(measure_args(log, "--noise none --encoder robot"), dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    std::istringstream text(read_text(log));
    std::string line;
    std::getline(text, line);  // header
    const double two_pi = 6.283185307179586;
    const double steps_rad[6] = {two_pi / 3686400, two_pi / 3686400, two_pi / 3686400,
                                 two_pi / 2534400, two_pi / 2534400, two_pi / 2534400};
    std::size_t rows = 0;
    while (std::getline(text, line)) {
        std::istringstream cells(line);
        std::string cell;
        std::getline(cells, cell, ',');  // t
        for (int j = 0; j < 6; ++j) {
            std::getline(cells, cell, ',');
            const double counts = std::stod(cell) / steps_rad[j];
            EXPECT_NEAR(counts, std::round(counts), 1e-6) << line;
        }
        ++rows;
    }
    EXPECT_EQ(rows, 601u);
}

TEST(MeasureCommand, SensorFileAndItsErrors) {
    const auto dir = test::test_output_dir("measure_cli_sensor");
    const auto good = test::write_file(dir / "gauss.yaml", "name: gauss\nnoise: {kind: gaussian, sigma_rad: 0.001}\n");
    ASSERT_EQ(run_cli(measure_args(dir / "g.csv", "--sensor " + good.string()), dir).exit_code, 0);
    const auto bad = test::write_file(dir / "bad_sensor.yaml", "name: bad\nnoize: {kind: uniform}\n");
    const auto result = run_cli(measure_args(dir / "b.csv", "--sensor " + bad.string()), dir);
    EXPECT_NE(result.exit_code, 0);
    // The one YAML error format: file:line: key: what.
    EXPECT_NE(result.output.find(bad.string() + ":2: noize: unknown key"), std::string::npos) << result.output;
}

// A ROS-like sensor file that declares its rates: measured at one of them, refused at another.
TEST(MeasureCommand, ASensorFileDeclaresItsRates) {
    const auto dir = test::test_output_dir("measure_cli_rates");
    const auto ros50 = test::write_file(dir / "ros50.yaml", "name: ros\nstamp: {error_s: 0.001}\nrates_hz: [50]\n");
    ASSERT_EQ(run_cli(measure_args(dir / "r.csv", "--sensor " + ros50.string()), dir).exit_code, 0);
    const auto ros = test::write_file(dir / "ros.yaml", "name: ros\nstamp: {error_s: 0.001}\nrates_hz: [100]\n");
    const auto refused = run_cli(measure_args(dir / "r2.csv", "--sensor " + ros.string()), dir);
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_NE(refused.output.find(ros.string() + ":3: rates_hz: sensor 'ros' does not apply at 50 Hz"), std::string::npos)
        << refused.output;
}

TEST(MeasureCommand, RefusesContradictoryOptions) {
    const auto dir = test::test_output_dir("measure_cli_contradictions");
    const auto both = run_cli(measure_args(dir / "x.csv", "--noise-bound 0.01 --sigma 0.01"), dir);
    EXPECT_NE(both.exit_code, 0);
    EXPECT_NE(both.output.find("exclude each other"), std::string::npos) << both.output;
    const auto missing = run_cli(measure_args(dir / "y.csv", "--noise gaussian"), dir);
    EXPECT_NE(missing.exit_code, 0);
    EXPECT_NE(missing.output.find("needs --sigma"), std::string::npos) << missing.output;
    const auto grid = run_cli(measure_args(dir / "z.csv", "--encoder robot --quantization-step 0.001"), dir);
    EXPECT_NE(grid.exit_code, 0);
    // 50 Hz does not divide a 1030 Hz truth: refused before simulating.
    const auto rates = run_cli("measure " + test::shipped_scenario("periodic_toy").string() +
                                   " --rate 50 --truth-rate 1030 -o " + (dir / "w.csv").string(), dir);
    EXPECT_NE(rates.exit_code, 0);
    EXPECT_NE(rates.output.find("--truth-rate 1030 Hz is not a whole multiple of --rate 50 Hz"), std::string::npos)
        << rates.output;
}

}  // namespace
}  // namespace estbench

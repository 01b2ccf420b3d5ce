// `estbench simulate`, end to end: the truth CSV's header and rows, the realism summary, and
// errors for bad input.
#include "cli_run.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

using test::first_line;
using test::line_count;
using test::read_text;
using test::run_cli;

const std::string kTruthHeader =
    "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6";

TEST(SimulateCommand, WritesTheTruthCsv) {
    const auto dir = test::test_output_dir("simulate_cli");
    const auto truth = dir / "truth.csv";
    std::filesystem::remove(truth);
    const auto result =
        run_cli("simulate " + test::shipped_scenario("periodic_toy").string() + " --rate 100 -o " + truth.string(), dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::string text = read_text(truth);
    EXPECT_EQ(first_line(text), kTruthHeader);
    EXPECT_EQ(line_count(text), 1u + 1201u);  // header + t = 0, 0.01, ..., 12 s
    // The first row: t = 0 at Home, at rest.
    EXPECT_EQ(text.substr(kTruthHeader.size() + 1, 2), "0,");

    // Same command, same bytes.
    const auto again = dir / "truth_again.csv";
    ASSERT_EQ(run_cli("simulate " + test::shipped_scenario("periodic_toy").string() + " --rate 100 -o " +
                          again.string(), dir).exit_code, 0);
    EXPECT_EQ(read_text(again), text);
}

TEST(SimulateCommand, WithoutOutputsItSimulatesAndReportsTheSpeed) {
    const auto dir = test::test_output_dir("simulate_cli_report");
    const auto result = run_cli("simulate " + test::shipped_scenario("periodic_toy").string() + " --rate 100", dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("simulated periodic_toy: 12.000 s at 100 Hz in "), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("x real time), 1201 reports"), std::string::npos) << result.output;
    for (const auto& entry : std::filesystem::directory_iterator(dir))  // run_cli's own capture only
        EXPECT_EQ(entry.path().filename(), "cli_output.txt") << "wrote " << entry.path();
}

TEST(SimulateCommand, SummaryTabulatesEveryScenarioAndJoint) {
    const auto dir = test::test_output_dir("simulate_cli_summary");
    const auto result = run_cli("simulate --summary --rate 100 " + test::shipped_scenario("periodic_toy").string() +
                                    " " + test::shipped_scenario("chirp").string(), dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    for (const char* row : {"| periodic_toy | 1 |", "| periodic_toy | 6 |", "| chirp | 1 |", "| chirp | 6 |"})
        EXPECT_NE(result.output.find(row), std::string::npos) << row << "\n" << result.output;
    EXPECT_NE(result.output.find("| scenario | joint | peak speed (°/s)"), std::string::npos);
}

TEST(SimulateCommand, PlanPrintsEverySegmentWithoutSimulating) {
    const auto dir = test::test_output_dir("simulate_cli_plan");
    const auto result = run_cli("simulate --plan " + test::shipped_scenario("wiping_circle").string(), dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    // The approach, the circle, the lift and the dwells, each with its place in the file.
    for (const char* row : {"| 1 | start_dwell | dwell | ", "| 2 | wipe_approach | move | ", "| 3 | wipe | circle | ",
                            "| 4 | lift_off | move | ", "wiping_circle.yaml:34: trajectory.waypoints[0] (wipe).curve"})
        EXPECT_NE(result.output.find(row), std::string::npos) << row << "\n" << result.output;
    EXPECT_NE(result.output.find("| wipe | circle | 1.0053 | 203 |"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("simulated"), std::string::npos) << result.output;  // no simulation
}

TEST(SimulateCommand, BadScenarioNamesFileLineAndKey) {
    const auto dir = test::test_output_dir("simulate_cli_bad");
    const auto bad = test::write_file(dir / "bad.yaml", "name: bad\n" + test::jaco2_robot_section() +
                                                            "trajectory:\n  type: spiral\n");
    const auto truth = dir / "truth.csv";
    std::filesystem::remove(truth);
    const auto result = run_cli("simulate " + bad.string() + " --rate 100 -o " + truth.string(), dir);
    EXPECT_NE(result.exit_code, 0);
    EXPECT_NE(result.output.find(bad.string() + ":6: trajectory.type: expected one of waypoints, sinusoids, chirp, got 'spiral'"),
              std::string::npos)
        << result.output;
    EXPECT_FALSE(std::filesystem::exists(truth));
}

TEST(SimulateCommand, RefusesOutputForSeveralScenarios) {
    const auto dir = test::test_output_dir("simulate_cli_two");
    const auto result = run_cli("simulate " + test::shipped_scenario("periodic_toy").string() + " " +
                                    test::shipped_scenario("chirp").string() + " -o " + (dir / "t.csv").string(), dir);
    EXPECT_NE(result.exit_code, 0);
    EXPECT_NE(result.output.find("-o takes one scenario"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace estbench

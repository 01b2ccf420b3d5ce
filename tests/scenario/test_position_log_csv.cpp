// The measured-log writer (core/report/position_log_csv): header, exact numbers, gaps absent.
#include "report/atomic_file.hpp"
#include "report/position_log_csv.hpp"
#include "cli_run.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace estbench {
namespace {

TEST(PositionLogCsv, WritesHeaderAndShortestExactNumbers) {
    PositionLog log;
    log.joint_names = {"q1", "q2"};
    log.position_rad.joint_count = 2;
    log.time_s = {0.0, 0.02, 0.06};  // the sample at 0.04 s was dropped
    log.position_rad.data = {0.1, -2.5e-7, 1.0 / 3.0, 4.0, 5.5, -0.0};
    log.missed_samples = {0, 0, 1};
    const auto file = test::test_output_dir("position_log_csv") / "log.csv";
    write_position_log_csv(file, log);
    EXPECT_EQ(test::read_text(file),
              "t,q1,q2\n"
              "0,0.1,-2.5e-07\n"
              "0.02,0.3333333333333333,4\n"
              "0.06,5.5,-0\n");
    EXPECT_EQ(position_log_csv_header(6), "t,q1,q2,q3,q4,q5,q6");
}

TEST(PositionLogCsv, RefusesAMismatchedMatrix) {
    PositionLog log;
    log.position_rad.joint_count = 2;
    log.time_s = {0.0, 1.0};
    log.position_rad.data = {1.0, 2.0, 3.0};
    EXPECT_THROW(write_position_log_csv(test::test_output_dir("position_log_csv") / "bad.csv", log),
                 std::invalid_argument);
}

TEST(PositionLogCsv, UnwritableTargetIsAReportError) {
    PositionLog log;
    log.position_rad.joint_count = 1;
    log.time_s = {0.0};
    log.position_rad.data = {1.0};
    EXPECT_THROW(write_position_log_csv("/nonexistent-folder/x/log.csv", log), ReportWriteError);
}

}  // namespace
}  // namespace estbench

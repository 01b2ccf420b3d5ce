// The realism table (core/report/realism_table): one row per scenario and joint, percentages
// of the limits, and the per-scenario timing line.
#include "report/realism_table.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

TEST(RealismTable, RowsCarryPeaksAndPercentagesOfTheLimits) {
    ScenarioRealism s;
    s.scenario = "demo";
    s.duration_s = 10.0;
    s.report_rate_hz = 10000.0;
    s.wall_time_s = 0.5;
    s.max_tracking_error_rad = 0.00123;
    s.integrator_steps = 4321;
    JointRealism joint;
    joint.joint_name = "j1";
    joint.peak_speed_rad_s = 0.5 * 0.6283185307179586;  // half of 36 deg/s
    joint.speed_limit_rad_s = 0.6283185307179586;
    joint.peak_acceleration_rad_s2 = 1.0;               // 57.3 deg/s^2
    joint.peak_torque_nm = 7.625;
    joint.torque_limit_nm = 30.5;
    joint.saturated_fraction = 0.0;
    s.joints = {joint};
    const std::string table = realism_markdown_table({s});
    EXPECT_NE(table.find("| demo | 1 | 18.0 | 36 | 50 % | 57 | 7.62 | 30.5 | 25 % | 0.0 % |"), std::string::npos)
        << table;
    EXPECT_NE(table.find("| demo | 10.00 | 1.23 | 10000 | 4321 | 0.50 | 20.0 × |"), std::string::npos) << table;
}

}  // namespace
}  // namespace estbench

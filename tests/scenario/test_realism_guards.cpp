// The realism guards: every impossible scenario of issue 11 is refused with the figure and
// the place in the file, unless it says allow_unrealistic: true; the simulation-time guard
// catches a saturated, overspeeding arm that loading let through.
#include "scenario/realism_guards.hpp"
#include "scenario/scenario.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace estbench {
namespace {

using test::jaco2_robot_section;
using test::test_output_dir;
using test::write_file;

std::string refusal(const std::filesystem::path& file) {
    try {
        load_scenario(file);
    } catch (const ScenarioError& e) {
        return e.what();
    }
    return "";
}

std::string with_payload(double mass_kg, bool allow) {
    std::ostringstream text;
    text << "name: heavy\n" << jaco2_robot_section() << (allow ? "allow_unrealistic: true\n" : "")
         << "payload:\n  mass_kg: " << mass_kg << "\n"
         << "trajectory:\n  type: waypoints\n  waypoints:\n    - {position_m: [0.30, -0.40, 0.10], "
            "orientation_rpy_deg: [180, 0, 90], event: grasp}\n    - {named: home}\n";
    return text.str();
}

TEST(RealismGuards, PayloadsAboveTheRatingAreRefusedWithTheRatingsSource) {
    const auto dir = test_output_dir("realism_guards");
    for (double mass_kg : {2.5, 5.0}) {
        const std::string what = refusal(write_file(dir / "heavy.yaml", with_payload(mass_kg, false)));
        std::printf("%s\n", what.c_str());
        EXPECT_NE(what.find("heavy.yaml:6: payload.mass_kg"), std::string::npos) << what;
        EXPECT_NE(what.find("above the robot's rated payload of 2 kg"), std::string::npos) << what;
        EXPECT_NE(what.find("j2n6s300_actuators.yaml:"), std::string::npos) << what;  // where the rating is
    }
    EXPECT_EQ(refusal(write_file(dir / "heavy.yaml", with_payload(2.0, false))), "");
    EXPECT_EQ(refusal(write_file(dir / "heavy.yaml", with_payload(2.5, true))), "");
    EXPECT_TRUE(load_scenario(dir / "heavy.yaml").realism.allow_unrealistic);
}

TEST(RealismGuards, TargetsBelowTheWorkspaceFloorAreRefused) {
    const auto dir = test_output_dir("realism_guards");
    const std::string body = R"(trajectory:
  type: waypoints
  waypoints:
    - name: above
      position_m: [0.40, -0.30, 0.10]
      orientation_rpy_deg: [180, 0, 90]
    - name: below_table
      offset_m: [0.0, 0.0, -0.30]
)";
    const std::string what = refusal(write_file(dir / "floor.yaml", "name: floor\n" + jaco2_robot_section() + body));
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("floor.yaml:11: trajectory.waypoints[1] (below_table)"), std::string::npos) << what;
    EXPECT_NE(what.find("z = -0.2000 m"), std::string::npos) << what;
    EXPECT_NE(what.find("below the workspace floor at z = 0 m"), std::string::npos) << what;
    // A declared floor higher up refuses the first target too; the opt-out accepts both.
    const std::string higher = refusal(write_file(
        dir / "floor.yaml", "name: floor\n" + jaco2_robot_section() + "realism: {workspace_floor_z_m: 0.15}\n" + body));
    EXPECT_NE(higher.find("waypoints[0] (above)"), std::string::npos) << higher;
    EXPECT_EQ(refusal(write_file(dir / "floor.yaml",
                                 "name: floor\n" + jaco2_robot_section() + "allow_unrealistic: true\n" + body)),
              "");
}

TEST(RealismGuards, TheNeedsAtLeastAdviceNamesEveryJointAndOneDurationForAll) {
    const auto dir = test_output_dir("realism_guards");
    // From Home to all-180 degrees (joints 1-6 move by 95, 12, 123, 61, 97, 104 degrees) in 3 s.
    const auto candle = [&](double duration_s) {
        return refusal(write_file(dir / "fast.yaml", "name: fast\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  acceleration_limit_deg_s2: 200
  waypoints:
    - name: candle
      q_deg: [180, 180, 180, 180, 180, 180]
      duration_s: )" + std::to_string(duration_s) + "\n"));
    };
    const std::string what = candle(3.0);
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("fast.yaml:11: trajectory.waypoints[0] (candle).duration_s"), std::string::npos) << what;
    // 15/8 dq / 3 s against 36 °/s (joints 1-3) and 48 °/s (4-6): 1, 3, 5 and 6 are too fast.
    for (const char* joint : {"joint 1 ", "joint 3 ", "joint 5 ", "joint 6 "})
        EXPECT_NE(what.find(joint), std::string::npos) << joint << ": " << what;
    for (const char* joint : {"joint 2 ", "joint 4 "}) EXPECT_EQ(what.find(joint), std::string::npos) << what;
    // The one duration for all: joint 3's 122.6° at 36 °/s needs 15/8 * 122.6 / 36 = 6.39 s.
    EXPECT_NE(what.find("needs at least 6.39 s for all of them"), std::string::npos) << what;
    EXPECT_EQ(candle(6.39), "");
}

TEST(RealismGuards, GivenDurationsObeyTheAccelerationLimit) {
    const auto dir = test_output_dir("realism_guards");
    // 2° and 1° in 0.15 s: 25 and 12.5 °/s, within the speed limits, but 10/sqrt 3 * 2 / 0.15^2 =
    // 513 °/s² and 257 °/s², above the 200 °/s² limit. Both need sqrt(10/sqrt 3 * 2 / 200) = 0.24 s.
    const auto nudge = [&](double duration_s) {
        return refusal(write_file(dir / "jerk.yaml", "name: jerk\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  acceleration_limit_deg_s2: 200
  start: {q_deg: [180, 180, 180, 180, 180, 180]}
  waypoints:
    - name: nudge
      q_deg: [182, 180, 181, 180, 180, 180]
      duration_s: )" + std::to_string(duration_s) + "\n"));
    };
    const std::string what = nudge(0.15);
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("jerk.yaml:12: trajectory.waypoints[0] (nudge).duration_s"), std::string::npos) << what;
    EXPECT_NE(what.find("joint 1 (j2n6s300_joint_1) would peak at 513.2 °/s² (limit 200 °/s², "
                        "acceleration_limit_deg_s2)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("joint 3 (j2n6s300_joint_3) would peak at 256.6 °/s²"), std::string::npos) << what;
    EXPECT_NE(what.find("needs at least 0.25 s"), std::string::npos) << what;
    EXPECT_EQ(nudge(0.25), "");
}

// A side file that rates the arm for 10 kg, so that loading lets 2.5 kg through and the
// simulation-time guard has to catch what the arm does with it.
std::filesystem::path generous_side_file(const std::filesystem::path& dir) {
    std::ifstream in(std::filesystem::path(ESTBENCH_SOURCE_DIR) / "robots" / "jaco2" / "j2n6s300_actuators.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string side = text.str();
    side.replace(side.find("rated_payload_kg: 2.0"), 21, "rated_payload_kg: 10");
    return write_file(dir / "generous_actuators.yaml", side);
}

TEST(RealismGuards, TheSimulationRefusesASaturatedArm) {
    const auto dir = test_output_dir("realism_guards");
    const std::filesystem::path urdf = std::filesystem::path(ESTBENCH_SOURCE_DIR) / "robots" / "jaco2" / "j2n6s300.urdf";
    const std::string head = "name: saturating\nrobot:\n  urdf: " + urdf.string() +
                             "\n  side_file: " + generous_side_file(dir).string() + "\n";
    // From the candle pose, joint 2 lowers the arm towards horizontal holding 2.5 kg: the
    // static torque on joint 2 (about 41 N·m at full reach) is above the actuator's 30.5 N·m.
    const std::string body = R"(payload: {mass_kg: 2.5, radius_m: 0.04, height_m: 0.2}
trajectory:
  type: waypoints
  start: {q_deg: [180, 180, 180, 180, 180, 180]}
  waypoints:
    - {name: grasp, q_deg: [180, 179, 180, 180, 180, 180], event: grasp}
    - {name: reach, q_deg: [180, 95, 180, 180, 180, 180], dwell_s: 0.5}
)";
    const Scenario scenario = load_scenario(write_file(dir / "saturating.yaml", head + body));
    try {
        simulate_scenario(scenario, 1000.0);
        FAIL() << "a saturating 2.5 kg simulation was accepted";
    } catch (const RealismError& e) {
        const std::string what = e.what();
        std::printf("%s\n", what.c_str());
        EXPECT_NE(what.find("scenario 'saturating' is not realistic"), std::string::npos) << what;
        EXPECT_NE(what.find("saturating.yaml:"), std::string::npos) << what;  // the segment's place
        EXPECT_NE(what.find("allow_unrealistic"), std::string::npos) << what;
    }
    const Scenario allowed = load_scenario(write_file(dir / "saturating.yaml", head + "allow_unrealistic: true\n" + body));
    EXPECT_NO_THROW(simulate_scenario(allowed, 1000.0));
}

// The simulation-time check on figures written by hand: each bound, its figure, its key.
TEST(RealismGuards, SimulatedFiguresAreComparedWithTheDeclaredBounds) {
    Scenario scenario;
    scenario.name = "made_up";
    scenario.file = "made_up.yaml";
    scenario.realism.where = "made_up.yaml:3: realism";
    scenario.segments.push_back({"lift", "move", "made_up.yaml:9: trajectory.waypoints[0] (lift)", 0.0, 2.0});
    ScenarioRealism realism;
    JointRealism joint;
    joint.joint_name = "j1";
    joint.speed_limit_rad_s = 1.0;
    joint.torque_limit_nm = 30.5;
    realism.joints.push_back(joint);
    EXPECT_FALSE(simulated_realism_violation(scenario, realism));

    realism.joints[0].peak_speed_rad_s = 1.2;  // 120 % of the limit, margin 10 %
    realism.joints[0].peak_speed_time_s = 1.5;
    auto what = simulated_realism_violation(scenario, realism);
    ASSERT_TRUE(what);
    EXPECT_NE(what->find("120 % of its 57 °/s limit"), std::string::npos) << *what;
    EXPECT_NE(what->find("made_up.yaml:9: trajectory.waypoints[0] (lift)"), std::string::npos) << *what;
    EXPECT_NE(what->find("made_up.yaml:3: realism.speed_limit_margin"), std::string::npos) << *what;
    scenario.realism.speed_limit_margin = 0.25;
    EXPECT_FALSE(simulated_realism_violation(scenario, realism));

    realism.joints[0].saturated_fraction = 0.093;
    what = simulated_realism_violation(scenario, realism);
    ASSERT_TRUE(what);
    EXPECT_NE(what->find("saturates its actuator (30.50 N·m) for 9.3 %"), std::string::npos) << *what;
    realism.joints[0].saturated_fraction = 0.0;

    realism.max_tracking_error_rad = 532.0;
    what = simulated_realism_violation(scenario, realism);
    ASSERT_TRUE(what);
    EXPECT_NE(what->find("532 rad off"), std::string::npos) << *what;
    scenario.realism.allow_unrealistic = true;
    EXPECT_FALSE(simulated_realism_violation(scenario, realism));
}

}  // namespace
}  // namespace estbench

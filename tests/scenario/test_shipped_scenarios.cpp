// The scenarios shipped in scenarios/ load, stay within the Jaco2's limits, and script what
// their comments say.
#include "scenario/scenario.hpp"
#include "scenario_files.hpp"
#include "trajectory/trajectory_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace estbench {
namespace {

constexpr double kPi = 3.141592653589793;

class ShippedScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenario, LoadsWithinTheLimits) {
    const Scenario s = load_scenario(test::shipped_scenario(GetParam()));
    EXPECT_EQ(s.name, GetParam());
    EXPECT_EQ(s.robot.joint_count(), 6u);
    ASSERT_TRUE(s.reference);
    EXPECT_EQ(s.reference->joint_count(), 6u);
    // Short enough for the default matrix, long enough to mean something.
    EXPECT_GE(s.duration_s, 10.0);
    EXPECT_LE(s.duration_s, 16.0);
    EXPECT_EQ(s.content_hash.size(), 64u);
    ASSERT_TRUE(s.sensor.has_value());

    const auto extremes = scan_trajectory(*s.reference, 1000.0);
    for (std::size_t j = 0; j < 6; ++j) {
        const JointDescription& joint = s.robot.joints[j];
        EXPECT_LE(extremes[j].peak_speed_rad_s, joint.velocity_limit_rad_s) << "joint " << j + 1;
        if (joint.lower_rad) {
            EXPECT_GE(extremes[j].min_q_rad, *joint.lower_rad) << "joint " << j + 1;
        }
        if (joint.upper_rad) {
            EXPECT_LE(extremes[j].max_q_rad, *joint.upper_rad) << "joint " << j + 1;
        }
    }
    // Starts and ends at rest, at Home.
    for (double t_s : {0.0, s.duration_s}) {
        std::vector<double> q(6), qd(6), qdd(6);
        s.reference->evaluate(t_s, q.data(), qd.data(), qdd.data());
        for (std::size_t j = 0; j < 6; ++j) {
            EXPECT_NEAR(q[j], s.robot.home_q_rad[j], 1e-9) << "t=" << t_s << " joint " << j + 1;
            EXPECT_NEAR(qd[j], 0.0, 1e-12);
            EXPECT_NEAR(qdd[j], 0.0, 1e-9);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedScenario,
                         ::testing::Values("pick_and_place", "periodic_toy", "chirp", "fast_reversals", "handover"));

double milestone_time(const Scenario& s, const std::string& name) {
    for (const auto& m : s.milestones)
        if (m.name == name) return m.time_s;
    ADD_FAILURE() << "no milestone " << name;
    return 0.0;
}

Pose pose_at(const Scenario& s, double t_s) {
    std::vector<double> q(6), qd(6), qdd(6);
    s.reference->evaluate(t_s, q.data(), qd.data(), qdd.data());
    return forward_kinematics(s.robot, q);
}

TEST(PickAndPlace, GraspsAtTheCylinderAndReleasesAtThePlace) {
    const Scenario s = load_scenario(test::shipped_scenario("pick_and_place"));
    ASSERT_TRUE(s.payload.has_value());
    EXPECT_EQ(s.payload->mass_kg, 0.3);
    ASSERT_EQ(s.payload_events.size(), 2u);
    EXPECT_TRUE(s.payload_events[0].attach);
    EXPECT_FALSE(s.payload_events[1].attach);
    EXPECT_GT(s.payload_events[0].time_s, 0.0);
    EXPECT_LT(s.payload_events[0].time_s, s.payload_events[1].time_s);
    EXPECT_LT(s.payload_events[1].time_s, s.duration_s);
    EXPECT_DOUBLE_EQ(s.payload_events[0].time_s, milestone_time(s, "at_cylinder"));
    EXPECT_DOUBLE_EQ(s.payload_events[1].time_s, milestone_time(s, "at_place"));

    // The hand is where the file puts it: over the cylinder and over the place, pointing down.
    const struct {
        const char* milestone;
        double x, y, z;
    } expected[] = {{"above_cylinder", 0.30, -0.50, 0.20}, {"at_cylinder", 0.30, -0.50, 0.06},
                    {"lift", 0.30, -0.50, 0.20},           {"above_place", 0.50, -0.30, 0.20},
                    {"at_place", 0.50, -0.30, 0.06},       {"retreat", 0.50, -0.30, 0.20}};
    for (const auto& e : expected) {
        const Pose pose = pose_at(s, milestone_time(s, e.milestone));
        EXPECT_NEAR(pose.position_m[0], e.x, 1e-4) << e.milestone;
        EXPECT_NEAR(pose.position_m[1], e.y, 1e-4) << e.milestone;
        EXPECT_NEAR(pose.position_m[2], e.z, 1e-4) << e.milestone;
        EXPECT_NEAR(pose.rotation[8], -1.0, 1e-3) << e.milestone << ": the hand's z axis points down";
    }
    // Computed moves use at most 90 % of each speed limit (speed_limit_fraction: 0.9).
    const auto extremes = scan_trajectory(*s.reference, 1000.0);
    for (std::size_t j = 0; j < 6; ++j)
        EXPECT_LE(extremes[j].peak_speed_rad_s, 0.9 * s.robot.joints[j].velocity_limit_rad_s + 1e-12);
}

TEST(PeriodicToy, FollowsTheSinusoidsInTheFile) {
    const Scenario s = load_scenario(test::shipped_scenario("periodic_toy"));
    EXPECT_EQ(s.trajectory_type, "sinusoids");
    // Between the ramps joint 1 is Home + 20 deg sin(2 pi 0.2 t).
    std::vector<double> q(6), qd(6), qdd(6);
    const double t_s = 5.3;
    s.reference->evaluate(t_s, q.data(), qd.data(), qdd.data());
    const double amplitude_rad = 20.0 * kPi / 180.0, w = 2 * kPi * 0.2;
    EXPECT_NEAR(q[0], s.robot.home_q_rad[0] + amplitude_rad * std::sin(w * t_s), 1e-12);
    EXPECT_NEAR(qd[0], amplitude_rad * w * std::cos(w * t_s), 1e-12);
}

}  // namespace
}  // namespace estbench

// Continuous Cartesian paths end to end: the shipped wiping circle (radius 8 cm at table
// height, written as one curve) is simulated with the hand within 2 mm of the commanded point
// and without stopping; IK stays on one branch along a path and returns to the same branch
// when a move is reversed; curve errors carry the file, line and key.
#include "scenario/path_tracking_error.hpp"
#include "scenario/scenario.hpp"
#include "scenario_files.hpp"
#include "sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

using test::jaco2_robot_section;
using test::shipped_scenario;
using test::test_output_dir;
using test::write_file;

const ScenarioSegment& path_segment(const Scenario& s) {
    for (const ScenarioSegment& segment : s.segments)
        if (segment.curve) return segment;
    throw std::runtime_error("no path segment");
}

TEST(CartesianPath, WipingCircleIsTrackedWithin2mmWithoutStopping) {
    const Scenario scenario = load_scenario(shipped_scenario("wiping_circle"));
    const ScenarioSegment& wipe = path_segment(scenario);
    EXPECT_EQ(wipe.kind, "circle");
    EXPECT_NEAR(wipe.curve->length_m(), 2.0 * 2.0 * 3.141592653589793 * 0.08, 1e-5);  // two turns of r = 8 cm
    const SimulationResult result = simulate_scenario(scenario, 1000.0);
    const std::vector<PathTrackingError> errors = path_tracking_errors(scenario, result.truth);
    ASSERT_EQ(errors.size(), 1u);
    std::printf("wiping circle: simulated hand within %.3f mm of the commanded point (reference %.4f mm), "
                "slowest cruise speed %.4f m/s\n",
                1000.0 * errors[0].max_truth_error_m, 1000.0 * errors[0].max_reference_error_m,
                errors[0].min_hand_speed_m_s);
    EXPECT_LE(errors[0].max_truth_error_m, 0.002);
    EXPECT_LE(errors[0].max_reference_error_m, 0.0005);
    // No stop: during the constant-rate part the hand keeps within 10 % of the cruise speed,
    // length / (duration - ramp) of the time law.
    const double cruise_m_s = wipe.curve->length_m() * wipe.path->time_law().cruise_rate_per_s();
    EXPECT_GT(errors[0].min_hand_speed_m_s, 0.9 * cruise_m_s);
}

TEST(CartesianPath, IkFollowsOneBranchAlongTheCircle) {
    const Scenario scenario = load_scenario(shipped_scenario("wiping_circle"));
    const ScenarioSegment& wipe = path_segment(scenario);
    EXPECT_GE(wipe.knots, 200u);                             // every 5 mm of 1 m of arc
    EXPECT_LT(wipe.largest_knot_step_rad, 3.0 * 3.14159 / 180.0);  // no joint jumps more than 3° per knot
    // The circle closes: after whole turns the joints are back where the circle started.
    double start[6], end[6], qd[6], qdd[6];
    wipe.path->evaluate(0.0, start, qd, qdd);
    wipe.path->evaluate(wipe.duration_s, end, qd, qdd);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(end[j], start[j], 1e-3) << "joint " << j + 1;
}

TEST(CartesianPath, ATiltAndItsReverseLandOnTheSameBranch) {
    const auto dir = test_output_dir("cartesian_path");
    const auto file = write_file(dir / "tilt.yaml", "name: tilt\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  start: {position_m: [0.40, -0.30, 0.20], orientation_rpy_deg: [180, 0, 90]}
  waypoints:
    - name: tilt
      offset_m: [0, 0, 0]
      orientation_rpy_deg: [150, 0, 90]
    - name: back
      offset_m: [0, 0, 0]
      orientation_rpy_deg: [180, 0, 90]
)");
    const Scenario s = load_scenario(file);
    const std::vector<double>& tilted = s.segments.front().end_q_rad;
    double q0[6], qd[6], qdd[6];
    s.reference->evaluate(0.0, q0, qd, qdd);
    const std::vector<double>& back = s.segments.back().end_q_rad;
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(back[j], q0[j], 1e-4) << "joint " << j + 1;
    // And the tilt itself is a small move: no joint swings by more than 60°.
    for (int j = 0; j < 6; ++j) EXPECT_LT(std::abs(tilted[j] - q0[j]), 60.0 * 3.14159 / 180.0) << "joint " << j + 1;
}

// The reference joints (no simulation) put the hand on a figure-eight and on a via-point curve:
// the IK knots and the joint splines between them.
TEST(CartesianPath, FigureEightAndViaPointsAreFollowedByTheReference) {
    const auto dir = test_output_dir("cartesian_path");
    const auto file = write_file(dir / "curves.yaml", "name: curves\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  start: {position_m: [0.40, -0.30, 0.10], orientation_rpy_deg: [180, 0, 90]}
  waypoints:
    - name: eight
      curve: {kind: figure_eight, center_m: [0.40, -0.30, 0.10], half_width_m: 0.08, half_height_m: 0.04}
    - name: via
      curve: {kind: through, points_m: [[0.45, -0.25, 0.12], [0.50, -0.30, 0.10], [0.45, -0.35, 0.08]]}
)");
    const Scenario s = load_scenario(file);
    int paths = 0;
    for (const ScenarioSegment& segment : s.segments) {
        if (!segment.curve) continue;
        ++paths;
        EXPECT_EQ(segment.kind, paths == 1 ? "figure_eight" : "through");
        std::vector<std::vector<double>> q;
        std::vector<Point3> commanded;
        double qk[6], qd[6], qdd[6];
        for (int k = 0; k <= 400; ++k) {
            const double t = segment.duration_s * k / 400.0;
            segment.path->evaluate(t, qk, qd, qdd);
            q.emplace_back(qk, qk + 6);
            commanded.push_back(segment.curve->position_m(segment.path->time_law().evaluate(t).position));
        }
        const std::vector<Pose> hand = forward_kinematics_path(s.robot, q);
        double worst_m = 0.0;
        for (std::size_t i = 0; i < hand.size(); ++i)
            worst_m = std::max(worst_m, std::hypot(hand[i].position_m[0] - commanded[i][0],
                                                   hand[i].position_m[1] - commanded[i][1],
                                                   hand[i].position_m[2] - commanded[i][2]));
        std::printf("%s: reference hand within %.4f mm of the curve\n", segment.kind.c_str(), 1000.0 * worst_m);
        EXPECT_LT(worst_m, 0.0005) << segment.kind;
    }
    EXPECT_EQ(paths, 2);
    // The via-point curve starts where the figure-eight ended (its centre): no approach move.
    for (const ScenarioSegment& segment : s.segments) EXPECT_NE(segment.name, "via_approach");
}

TEST(CartesianPath, CurveErrorsNameTheFileLineAndKey) {
    const auto dir = test_output_dir("cartesian_path");
    const auto file = write_file(dir / "far.yaml", "name: far\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  waypoints:
    - name: wipe
      curve: {kind: circle, center_m: [2.0, 0.0, 0.1], radius_m: 0.08}
)");
    try {
        load_scenario(file);
        FAIL() << "an unreachable circle was accepted";
    } catch (const ScenarioError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("far.yaml:9: trajectory.waypoints[0] (wipe).curve"), std::string::npos) << what;
        EXPECT_NE(what.find("cannot follow the circle"), std::string::npos) << what;
    }
    const auto bad_kind = write_file(dir / "kind.yaml", "name: kind\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  waypoints:
    - curve: {kind: spiral, center_m: [0.4, 0.0, 0.1]}
)");
    EXPECT_THROW(load_scenario(bad_kind), ScenarioError);
}

TEST(CartesianPath, AGivenDurationTooShortNamesEveryJointAndTheDurationForAll) {
    const auto dir = test_output_dir("cartesian_path");
    const auto file = write_file(dir / "fast.yaml", "name: fast\n" + jaco2_robot_section() + R"(trajectory:
  type: waypoints
  start: {position_m: [0.48, -0.30, 0.05], orientation_rpy_deg: [180, 0, 90]}
  waypoints:
    - name: wipe
      curve: {kind: circle, center_m: [0.40, -0.30, 0.05], radius_m: 0.08}
      duration_s: 1.0
)");
    try {
        load_scenario(file);
        FAIL() << "a 1 s circle was accepted";
    } catch (const ScenarioError& e) {
        const std::string what = e.what();
        std::printf("%s\n", what.c_str());
        EXPECT_NE(what.find("fast.yaml:11: trajectory.waypoints[0] (wipe).duration_s"), std::string::npos) << what;
        EXPECT_NE(what.find("joint 3"), std::string::npos) << what;
        EXPECT_NE(what.find("joint 5"), std::string::npos) << what;
        EXPECT_NE(what.find("needs at least"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace estbench

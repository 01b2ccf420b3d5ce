// A bad scenario file gets an error that names the file, the line and the key, and says what
// was wrong: unknown keys, wrong types, missing keys, unreachable waypoints, moves faster than
// the speed limits, joints out of range.
#include "scenario/scenario.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <string>

namespace estbench {
namespace {

using test::jaco2_robot_section;
using test::test_output_dir;
using test::write_file;

// Lines 1-4 are the name and the robot; `body` starts at line 5.
std::filesystem::path scenario_file(const std::string& name, const std::string& body) {
    return write_file(test_output_dir("errors") / (name + ".yaml"),
                      "name: " + name + "\n" + jaco2_robot_section() + body);
}

std::string load_error(const std::filesystem::path& file) {
    try {
        load_scenario(file);
    } catch (const ScenarioError& e) {
        return e.what();
    }
    return "(loaded without error)";
}

std::string six_sinusoids(const std::string& first_joint) {
    std::string text = "    - " + first_joint + "\n";
    for (int j = 1; j < 6; ++j) text += "    - {amplitude_deg: 5, frequency_hz: 0.2}\n";
    return text;
}

const std::string kSinusoidHead =
    "trajectory:\n"            // 5
    "  type: sinusoids\n"      // 6
    "  duration_s: 4\n"        // 7
    "  ramp_in_s: 1\n"         // 8
    "  joints:\n";             // 9; joints from line 10

const std::string kWaypointHead =
    "payload: {mass_kg: 0.3}\n"  // 5
    "trajectory:\n"              // 6
    "  type: waypoints\n"        // 7
    "  waypoints:\n"             // 8
    "    - name: first\n";       // 9; the waypoint's keys from line 10

TEST(ScenarioErrors, AWellFormedFileLoads) {
    const auto file = scenario_file("good", kSinusoidHead + six_sinusoids("{amplitude_deg: 5, frequency_hz: 0.2}"));
    EXPECT_EQ(load_error(file), "(loaded without error)");
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
    const auto file = scenario_file(
        "unknown_key", kSinusoidHead + six_sinusoids("{amplitude_deg: 5, frequency_hz: 0.2}") + "sensors: {}\n");
    EXPECT_EQ(load_error(file), file.string() +
                                    ":16: sensors: unknown key (expected one of: name, description, robot, "
                                    "simulation, payload, trajectory, sensor, realism, allow_unrealistic)");
}

TEST(ScenarioErrors, UnknownKeyInAJointEntry) {
    const auto file = scenario_file("unknown_joint_key",
                                    kSinusoidHead + six_sinusoids("{amplitude_deg: 5, frequency: 0.2}"));
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":10: trajectory.joints[0].frequency: unknown key", 0), 0u)
        << message;
}

TEST(ScenarioErrors, WrongType) {
    const auto file = scenario_file("wrong_type", "payload: {mass_kg: heavy}\n" + kSinusoidHead +
                                                      six_sinusoids("{amplitude_deg: 5, frequency_hz: 0.2}"));
    EXPECT_EQ(load_error(file), file.string() + ":5: payload.mass_kg: expected a finite number, got 'heavy'");
}

TEST(ScenarioErrors, MissingKey) {
    const auto no_trajectory = scenario_file("missing_trajectory", "payload: {mass_kg: 0.3}\n");
    EXPECT_EQ(load_error(no_trajectory), no_trajectory.string() + ":1: trajectory: missing: this key is required");
    const auto no_frequency =
        scenario_file("missing_frequency", kSinusoidHead + six_sinusoids("{amplitude_deg: 5}"));
    EXPECT_EQ(load_error(no_frequency),
              no_frequency.string() + ":10: trajectory.joints[0].frequency_hz: missing: this key is required");
}

TEST(ScenarioErrors, WrongNumberOfJoints) {
    std::string five;
    for (int j = 0; j < 5; ++j) five += "    - {amplitude_deg: 5, frequency_hz: 0.2}\n";
    const auto file = scenario_file("five_joints", kSinusoidHead + five);
    EXPECT_EQ(load_error(file), file.string() + ":10: trajectory.joints: expected a list of 6 values, got 5");
}

TEST(ScenarioErrors, UnreachableWaypoint) {
    const auto file = scenario_file("unreachable", kWaypointHead + "      position_m: [1.5, 0.0, 0.3]\n");
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":10: trajectory.waypoints[0] (first).position_m: the arm cannot "
                                            "reach end-effector position [1.5, 0, 0.3] m",
                            0),
              0u)
        << message;
}

TEST(ScenarioErrors, MoveFasterThanTheSpeedLimit) {
    // Joint 1 from Home (275.29 deg) to 300 deg in 0.5 s peaks at 15/8 * 24.71 / 0.5 = 92.67 deg/s.
    const auto file = scenario_file("too_fast", kWaypointHead +
                                                    "      q_deg: [300, 170, 60, 240, 80, 75]\n"
                                                    "      duration_s: 0.5\n");
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":11: trajectory.waypoints[0] (first).duration_s: a 0.5 s move is "
                                            "faster than the limits allow: joint 1 (j2n6s300_joint_1) would "
                                            "peak at 92.67 °/s (limit 36 °/s) and 570.7 °/s² (limit 200 °/s², "
                                            "acceleration_limit_deg_s2); it needs at least 1.29 s for all of them",
                            0),
              0u)
        << message;
}

TEST(ScenarioErrors, OscillationFasterThanTheSpeedLimit) {
    // 30 deg at 1 Hz: 188 deg/s on joint 1.
    const auto file = scenario_file("fast_sine", kSinusoidHead + six_sinusoids("{amplitude_deg: 30, frequency_hz: 1}"));
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":10: trajectory.joints[0]: joint 1 (j2n6s300_joint_1) would reach", 0),
              0u)
        << message;
    EXPECT_NE(message.find("faster than its limit of 36 °/s"), std::string::npos) << message;
}

TEST(ScenarioErrors, JointOutsideItsRange) {
    const auto file = scenario_file("out_of_range", kWaypointHead + "      q_deg: [270, 30, 60, 240, 80, 75]\n");
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":10: trajectory.waypoints[0] (first).q_deg: joint 2 (j2n6s300_joint_2) "
                                            "at 30° is outside its range 47° .. 313°",
                            0),
              0u)
        << message;
}

TEST(ScenarioErrors, TwoTargetsInOneWaypoint) {
    const auto file = scenario_file("two_targets", kWaypointHead + "      named: home\n      offset_m: [0, 0, 0.1]\n");
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":9: trajectory.waypoints[0] (first): give only one of: q_deg, q_rad, "
                                            "named, position_m, offset_m",
                            0),
              0u)
        << message;
}

TEST(ScenarioErrors, GraspNeedsAPayloadAndReleaseNeedsAGrasp) {
    const auto no_payload = scenario_file("grasp_without_payload",
                                          "trajectory:\n  type: waypoints\n  waypoints:\n"
                                          "    - {named: home, duration_s: 1, event: grasp}\n");
    EXPECT_EQ(load_error(no_payload), no_payload.string() +
                                          ":8: trajectory.waypoints[0] (waypoint_1).event: grasp needs a "
                                          "payload: section describing the object");
    const auto no_grasp = scenario_file("release_without_grasp", kWaypointHead + "      named: home\n"
                                                                               "      event: release\n");
    EXPECT_EQ(load_error(no_grasp), no_grasp.string() +
                                        ":11: trajectory.waypoints[0] (first).event: release while the hand "
                                        "holds nothing");
}

// Found by fuzz_scenario_yaml: a mutated duration of hours made loading alone take minutes (the
// reference is sampled at 1 kHz) and its truth would not fit in memory. At most 600 s.
TEST(ScenarioErrors, AMotionLongerThanTenMinutesIsRefused) {
    const auto long_dwell = scenario_file("long_dwell", kWaypointHead + "      named: home\n"
                                                                        "      duration_s: 400\n"
                                                                        "      dwell_s: 250\n");
    EXPECT_EQ(load_error(long_dwell), long_dwell.string() +
                                          ":12: trajectory.waypoints[0] (first).dwell_s: the motion would last 650 s "
                                          "up to here; a scenario lasts at most 600 s");
    std::string head = kSinusoidHead;
    head.replace(head.find("duration_s: 4"), 13, "duration_s: 601");
    const auto long_sine = scenario_file("long_sine", head + six_sinusoids("{amplitude_deg: 5, frequency_hz: 0.2}"));
    EXPECT_EQ(load_error(long_sine), long_sine.string() +
                                         ":7: trajectory.duration_s: expected at most 600 s (the longest motion a "
                                         "scenario may describe)");
}

TEST(ScenarioErrors, AnOscillationFasterThan100HzIsRefused) {
    const auto fast = scenario_file("fast_sine", kSinusoidHead + six_sinusoids("{amplitude_deg: 3, frequency_hz: 1.1e93}"));
    EXPECT_EQ(load_error(fast), fast.string() +
                                    ":10: trajectory.joints[0].frequency_hz: expected at most 100 Hz (the fastest "
                                    "oscillation a scenario may ask of a joint)");
    std::string chirp = kSinusoidHead;
    chirp.replace(chirp.find("sinusoids"), 9, "chirp");
    chirp.replace(chirp.find("  joints:"), 9, "  start_frequency_hz: 0.1\n  end_frequency_hz: 150\n  joints:");
    std::string joints;
    for (int j = 0; j < 6; ++j) joints += "    - {amplitude_deg: 2}\n";
    const auto fast_chirp = scenario_file("fast_chirp", chirp + joints);
    EXPECT_EQ(load_error(fast_chirp), fast_chirp.string() +
                                          ":10: trajectory.end_frequency_hz: expected at most 100 Hz (the fastest "
                                          "oscillation a scenario may ask of a joint)");
}

TEST(ScenarioErrors, RobotFileThatDoesNotExist) {
    const auto file = write_file(test_output_dir("errors") / "no_robot.yaml",
                                 "name: no_robot\nrobot:\n  urdf: nowhere.urdf\n  side_file: nowhere.yaml\n");
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":3: robot.urdf: no such file: ", 0), 0u) << message;
}

TEST(ScenarioErrors, InvalidYamlAndMissingFile) {
    const auto file = scenario_file("bad_yaml", "trajectory: [unclosed\n");
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind(file.string() + ":", 0), 0u) << message;
    EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;
    const auto missing = test_output_dir("errors") / "does_not_exist.yaml";
    // Named with its resolved path, since a relative path is read against the working folder.
    EXPECT_EQ(load_error(missing), missing.string() + ": cannot read the scenario file: no such file (resolved: " +
                                       std::filesystem::absolute(missing).lexically_normal().string() + ")");
}

}  // namespace
}  // namespace estbench

// A scenario: what the simulated arm does, read from a YAML file in scenarios/ (every key is
// documented in docs/scenarios.md). Loading resolves everything the simulation needs: the robot,
// the concrete reference trajectory (Cartesian waypoints already turned into joint targets by
// inverse kinematics and every move checked against the joint speed limits), the payload and
// its grasp and release events, and the integrator settings.
#pragma once

#include "robot/robot_description.hpp"
#include "sensor/sensor_model.hpp"
#include "sim/simulation.hpp"
#include "trajectory/cartesian_curve.hpp"
#include "trajectory/joint_path_trajectory.hpp"
#include "trajectory/reference_trajectory.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// A bad scenario file; what() reads "<file>:<line>: <key>: <what was wrong or expected>".
class ScenarioError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The longest motion a scenario may describe (s). Its truth at 10 kHz is 10,000 rows per second
// (600 s: 6 million rows, ~1.7 GiB in memory), and loading samples it at 1 kHz; longer files are
// refused rather than left to exhaust memory or time (found by fuzz_scenario_yaml).
inline constexpr double max_scenario_duration_s = 600.0;

// The fastest joint oscillation a sinusoid or chirp may ask for. Loading scans the reference at
// 200 samples per period of its fastest oscillation: a mutated 1e93 Hz made that scan's sample
// count overflow (found by fuzz_scenario_yaml), and 1e5 Hz for 600 s would take hours. No arm
// follows 100 Hz (3 deg at 100 Hz already needs 2e4 rad/s^2; the realism guard stops far lower).
inline constexpr double max_oscillation_frequency_hz = 100.0;

// The `simulation:` section.
struct ScenarioSimulationSettings {
    double accuracy = 1e-8;  // relative accuracy of Simbody's error-controlled integrator
    bool friction = true;    // joint friction from the robot's side file
    bool gravity = true;
};

// A named instant of the scripted motion (a waypoint reached, a grasp), for reports and plots.
struct ScenarioMilestone {
    std::string name;
    double time_s = 0.0;
};

// The `realism:` section and `allow_unrealistic:`: what the truth must respect for a scenario
// to be simulated (docs/scenarios.md, "Realism guards"). Loading refuses a payload above the
// robot's rating, a target below the workspace floor and a move above the speed or
// acceleration limit; simulating refuses saturated actuators, speeds above the limits by more
// than the margin and tracking worse than the bound. allow_unrealistic turns all of them off.
struct ScenarioRealismBounds {
    double workspace_floor_z_m = 0.0;        // end-effector targets and path points stay above
    double speed_limit_margin = 0.10;        // simulated |qd| <= (1 + margin) * speed limit
    double tracking_error_bound_rad = 0.05;  // max |q - q_ref| of the simulation (~3°)
    double torque_saturation_fraction = 0.0; // share of reports allowed at the actuator's peak
    bool allow_unrealistic = false;
    std::string where;                       // "file:line: realism" (or the file) for messages
};

// One segment of the scripted motion, as `estbench simulate --plan` prints it: a joint move,
// a dwell or a Cartesian path, with its timing, its end targets and its reference peaks.
struct ScenarioSegment {
    std::string name;
    std::string kind;   // "move", "dwell", "circle", "figure_eight", "through", "sinusoids", "chirp"
    std::string where;  // "file:line: key" of the part of the file that made it
    double start_s = 0.0;
    double duration_s = 0.0;
    std::vector<double> end_q_rad;
    std::vector<double> peak_speed_rad_s;          // of the reference in this segment
    std::vector<double> peak_acceleration_rad_s2;
    // Cartesian paths only: the curve, the joint path that follows it (its time law maps the
    // segment's local time to the curve parameter) and the hand's fixed orientation.
    std::shared_ptr<const CartesianCurve> curve;
    std::shared_ptr<const JointPathTrajectory> path;
    std::array<double, 9> orientation{};
    std::size_t knots = 0;
    double largest_knot_step_rad = 0.0;  // largest joint change between neighbouring IK knots
};

struct Scenario {
    std::filesystem::path file;
    std::string name;         // `name:`; an identifier, used in result folders and CSV cells
    std::string description;  // `description:`, free text
    std::string trajectory_type;  // "waypoints", "sinusoids" or "chirp"

    std::filesystem::path urdf_file;  // resolved against the scenario file's folder
    std::filesystem::path side_file;
    RobotDescription robot;

    std::shared_ptr<const ReferenceTrajectory> reference;
    double duration_s = 0.0;  // simulated time: the reference's duration
    std::vector<ScenarioMilestone> milestones;
    std::vector<ScenarioSegment> segments;  // in time order, covering [0, duration_s]
    ScenarioRealismBounds realism;

    std::optional<PayloadSpec> payload;
    std::vector<PayloadEvent> payload_events;  // sorted by time
    ScenarioSimulationSettings simulation;

    std::optional<SensorModel> sensor;  // the optional default `sensor:` section

    // SHA-256 (hex) over the scenario file's bytes and the robot files' bytes: the key under
    // which a simulated truth may be cached. Any edit to any of the three changes it.
    std::string content_hash;
};

// Reads, checks and resolves a scenario file. Throws ScenarioError naming the file, the line
// and the key for: a file that cannot be read or parsed, an unknown or missing key, a wrong
// type or value, a robot file that cannot be loaded, a Cartesian waypoint the arm cannot reach,
// a joint target outside the joint's range, a move faster than the joint speed or acceleration
// limits, and (unless allow_unrealistic) a payload above the robot's rating or a target below
// the workspace floor.
Scenario load_scenario(const std::filesystem::path& file);

class RealismError : public SimulationError {
public:
    using SimulationError::SimulationError;
};

// The pipeline from scenario to ground truth: builds the simulation options (report rate,
// duration, accuracy, payload and its events) and runs the simulation. Throws SimulationError;
// unless the scenario allows it, a RealismError (a SimulationError) when the simulated arm
// saturates, overspeeds or tracks worse than the scenario's realism bounds.
SimulationResult simulate_scenario(const Scenario& scenario, double report_rate_hz);

}  // namespace estbench

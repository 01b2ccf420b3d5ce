// A scenario: what the simulated arm does, read from a YAML file in scenarios/ (every key is
// documented in docs/scenarios.md). Loading resolves everything the simulation needs: the robot,
// the concrete reference trajectory (Cartesian waypoints already turned into joint targets by
// inverse kinematics and every move checked against the joint speed limits), the payload and
// its grasp and release events, and the integrator settings.
#pragma once

#include "robot/robot_description.hpp"
#include "sensor/sensor_model.hpp"
#include "sim/simulation.hpp"
#include "trajectory/reference_trajectory.hpp"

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
// a joint target outside the joint's range, and a move faster than the joint speed limits.
Scenario load_scenario(const std::filesystem::path& file);

// The pipeline from scenario to ground truth: builds the simulation options (report rate,
// duration, accuracy, payload and its events) and runs the simulation. Throws SimulationError.
SimulationResult simulate_scenario(const Scenario& scenario, double report_rate_hz);

}  // namespace estbench

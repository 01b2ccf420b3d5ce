// load_scenario: the top level of a scenario file (see docs/scenarios.md for every key).
#include "hashing/sha256.hpp"
#include "scenario/realism_guards.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_hash.hpp"
#include "scenario/scenario_node.hpp"
#include "scenario/trajectory_readers.hpp"
#include "trajectory/trajectory_error.hpp"
#include "trajectory/trajectory_scan.hpp"

#include <yaml-cpp/yaml.h>

#include <system_error>

namespace estbench {

namespace {

// A missing file is named with its resolved path (yaml/strict_node.hpp).
YAML::Node parse_file(const std::filesystem::path& file) {
    return load_yaml_file(file, "scenario", raise_scenario_error);
}

std::filesystem::path resolve_robot_file(const ScenarioNode& node, const std::filesystem::path& folder) {
    const std::filesystem::path written = node.as_text();
    const std::filesystem::path resolved = written.is_absolute() ? written : folder / written;
    std::error_code error;
    if (!std::filesystem::is_regular_file(resolved, error))
        node.fail("no such file: " + resolved.lexically_normal().string() +
                  " (relative paths are relative to the scenario file's folder)");
    return resolved.lexically_normal();
}

ScenarioSimulationSettings read_simulation(const ScenarioNode& node) {
    ScenarioSimulationSettings settings;
    if (!node.present()) return settings;
    node.require_mapping({"accuracy", "friction", "gravity"});
    if (const ScenarioNode a = node.child("accuracy"); a.present()) {
        settings.accuracy = a.as_positive_number();
        if (settings.accuracy > 1e-2) a.fail("expected a relative accuracy in (0, 0.01]");
    }
    if (const ScenarioNode f = node.child("friction"); f.present()) settings.friction = f.as_bool();
    if (const ScenarioNode g = node.child("gravity"); g.present()) settings.gravity = g.as_bool();
    return settings;
}

std::optional<PayloadSpec> read_payload(const ScenarioNode& node) {
    if (!node.present()) return std::nullopt;
    node.require_mapping({"mass_kg", "radius_m", "height_m", "offset_in_hand_m"});
    PayloadSpec payload;
    payload.mass_kg = node.required("mass_kg").as_positive_number();
    if (const ScenarioNode r = node.child("radius_m"); r.present()) payload.radius_m = r.as_positive_number();
    if (const ScenarioNode h = node.child("height_m"); h.present()) payload.height_m = h.as_positive_number();
    if (const ScenarioNode o = node.child("offset_in_hand_m"); o.present()) {
        const std::vector<double> xyz = o.as_numbers(3);
        payload.offset_in_hand_m = {xyz[0], xyz[1], xyz[2]};
    }
    return payload;
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file) {
    const ScenarioNode root = ScenarioNode::root(file, parse_file(file));
    root.require_mapping({"name", "description", "robot", "simulation", "payload", "trajectory", "sensor",
                          "realism", "allow_unrealistic"});

    Scenario scenario;
    scenario.file = file;
    scenario.name = root.required("name").as_identifier();
    if (const ScenarioNode d = root.child("description"); d.present()) scenario.description = d.as_text();

    const ScenarioNode robot = root.required("robot");
    robot.require_mapping({"urdf", "side_file"});
    const std::filesystem::path folder = file.parent_path();
    scenario.urdf_file = resolve_robot_file(robot.required("urdf"), folder);
    scenario.side_file = resolve_robot_file(robot.required("side_file"), folder);
    try {
        scenario.robot = load_robot_description(scenario.urdf_file, scenario.side_file);
    } catch (const RobotDescriptionError& e) {
        robot.fail(std::string("cannot load the robot: ") + e.what());
    }

    scenario.simulation = read_simulation(root.child("simulation"));
    scenario.realism = read_realism_bounds(root);
    scenario.payload = read_payload(root.child("payload"));
    if (scenario.payload)
        check_payload_rating(root.child("payload").child("mass_kg"), scenario.payload->mass_kg, scenario.robot,
                             scenario.realism);

    const ScenarioNode trajectory = root.required("trajectory");
    if (!trajectory.yaml().IsMap()) trajectory.fail("expected a mapping with a type: key");
    const std::string type =
        trajectory.required("type").as_choice({"waypoints", "sinusoids", "chirp"});
    scenario.trajectory_type = type;
    try {
        TrajectoryReading reading =
            type == "waypoints"
                ? read_waypoint_trajectory(trajectory, scenario.robot, scenario.payload.has_value(),
                                           scenario.realism)
                : read_oscillation_trajectory(trajectory, scenario.robot, type);
        scenario.reference = std::move(reading.reference);
        scenario.milestones = std::move(reading.milestones);
        scenario.payload_events = std::move(reading.payload_events);
        scenario.segments = std::move(reading.segments);
    } catch (const TrajectoryError& e) {
        trajectory.fail(e.what());
    } catch (const SimulationError& e) {  // forward/inverse kinematics refused the robot model
        trajectory.fail(std::string("kinematics failed: ") + e.what());
    }
    scenario.duration_s = scenario.reference->duration_s();
    if (scenario.segments.empty()) {  // sinusoids, chirps: one segment, the whole motion
        ScenarioSegment whole;
        whole.name = type;
        whole.kind = type;
        whole.where = trajectory.where();
        whole.duration_s = scenario.duration_s;
        const std::size_t n = scenario.reference->joint_count();
        std::vector<double> qd(n), qdd(n);
        whole.end_q_rad.resize(n);
        scenario.reference->evaluate(scenario.duration_s, whole.end_q_rad.data(), qd.data(), qdd.data());
        for (const JointExtremes& e : scan_trajectory(*scenario.reference, 1000.0)) {
            whole.peak_speed_rad_s.push_back(e.peak_speed_rad_s);
            whole.peak_acceleration_rad_s2.push_back(e.peak_acceleration_rad_s2);
        }
        scenario.segments.push_back(std::move(whole));
    }

    if (const ScenarioNode sensor = root.child("sensor"); sensor.present()) {
        scenario.sensor = parse_sensor_model(sensor);  // errors are ScenarioErrors, with their line
        if (scenario.sensor->name.empty()) scenario.sensor->name = scenario.name + "_sensor";
    }

    try {
        scenario.content_hash = scenario_content_hash(file, scenario.urdf_file, scenario.side_file);
    } catch (const HashError& e) {
        throw ScenarioError(e.what());
    }
    return scenario;
}

}  // namespace estbench

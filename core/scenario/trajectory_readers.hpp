// The `trajectory:` section of a scenario file, by its `type`:
//   waypoints   minimum-jerk joint moves through joint or Cartesian waypoints, continuous
//               Cartesian paths (circle, figure-eight, via points; cartesian_path_reader.cpp),
//               dwells and grasp/release events (waypoint_trajectory_reader.cpp)
//   sinusoids   one sinusoid per joint, with smooth ramps (oscillation_trajectory_reader.cpp)
//   chirp       one linear or exponential chirp per joint, with smooth ramps (same file)
#pragma once

#include "robot/robot_description.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_node.hpp"

#include <memory>
#include <vector>

namespace estbench {

struct TrajectoryReading {
    std::shared_ptr<const ReferenceTrajectory> reference;
    std::vector<ScenarioMilestone> milestones;
    std::vector<PayloadEvent> payload_events;  // sorted by time
    std::vector<ScenarioSegment> segments;     // empty: the loader makes one for the whole
};

// `has_payload`: whether the scenario has a payload: section (grasp and release need one).
// `realism`: the bounds the targets are checked against (workspace floor).
TrajectoryReading read_waypoint_trajectory(const ScenarioNode& trajectory, const RobotDescription& robot,
                                           bool has_payload, const ScenarioRealismBounds& realism);

// `type` is "sinusoids" or "chirp".
TrajectoryReading read_oscillation_trajectory(const ScenarioNode& trajectory,
                                              const RobotDescription& robot, const std::string& type);

// The configuration a trajectory starts from or oscillates about when the file does not say:
// the robot's home configuration, or all zeros if it has none.
std::vector<double> default_configuration(const RobotDescription& robot);

}  // namespace estbench

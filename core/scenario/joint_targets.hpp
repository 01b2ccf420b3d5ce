// Joint targets from a scenario file. A target is given in exactly one way:
//   q_deg / q_rad     one angle per joint (deg or rad), in the robot's joint order
//   named             a configuration named in the robot's side file ("home")
//   position_m        an end-effector position in the base frame (m), reached by inverse
//                     kinematics seeded from the previous target
//   offset_m          a displacement (m, base frame) of the end effector from the previous target
// With position_m or offset_m, orientation_rpy_deg / orientation_rpy_rad set the end
// effector's orientation (URDF fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll));
// without them the hand keeps the previous target's orientation.
#pragma once

#include "robot/robot_description.hpp"
#include "scenario/scenario_node.hpp"
#include "sim/simulation.hpp"

#include <array>
#include <string>
#include <vector>

namespace estbench {

// The keys a target may use, for the allowed-key lists of the mappings that hold a target.
#define ESTBENCH_TARGET_KEYS \
    "q_deg", "q_rad", "named", "position_m", "offset_m", "orientation_rpy_deg", "orientation_rpy_rad"

// Reads the target held in mapping `node`. `previous_q_rad` is the previous joint target: the
// IK seed and the reference for offset_m and for a kept orientation. Fails (ScenarioError) when
// no target key or more than one is given, on a wrong type, a joint outside its range, or a pose
// the arm cannot reach. Continuous joints reached by IK are unwrapped to the turn nearest the
// previous target, so that no move spins a joint a needless full turn. `kinematics` is the
// robot's, shared by all the targets of a scenario.
std::vector<double> read_joint_target(const ScenarioNode& node, ArmKinematics& kinematics,
                                      const std::vector<double>& previous_q_rad);

// Whether `node` holds any target key.
bool has_joint_target(const ScenarioNode& node);

// Row-major rotation matrix of URDF roll-pitch-yaw angles (rad).
std::array<double, 9> rotation_from_rpy(double roll_rad, double pitch_rad, double yaw_rad);

// The joint-range check for one configuration: fails at `node` naming the first joint outside
// its [lower, upper] range.
void check_joint_ranges(const ScenarioNode& node, const RobotDescription& robot,
                        const std::vector<double>& q_rad);

}  // namespace estbench

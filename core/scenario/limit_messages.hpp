// The wording of a too-fast move: every joint over its speed or acceleration limit, with its
// figures, and the duration that satisfies all of them. Shared by joint moves and paths.
#pragma once

#include "robot/robot_description.hpp"
#include "trajectory/move_limit_check.hpp"

#include <string>
#include <vector>

namespace estbench {

// "joint 2 (name) would peak at 120 °/s (limit 36 °/s) and 2786 °/s² (limit 200 °/s²); joint 3 ..."
std::string describe_limit_excesses(const RobotDescription& robot, const std::vector<JointLimitExcess>& excesses);

}  // namespace estbench

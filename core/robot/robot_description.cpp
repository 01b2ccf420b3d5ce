// Combines the URDF tree and the side file into a RobotDescription: the actuated chain from the
// URDF's root to the side file's end-effector link, every link's inertia, and the fixed (or held)
// joints hanging off the chain.
#include "robot/robot_description.hpp"

#include "robot/actuator_file.hpp"
#include "robot/urdf_reader.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace estbench {
namespace {

using robot_detail::ActuatorFile;
using robot_detail::ActuatorSpec;
using robot_detail::UrdfJoint;
using robot_detail::UrdfJointType;
using robot_detail::UrdfTree;

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& what) {
    std::ostringstream message;
    message << path.string();
    if (line > 0) message << ':' << line;
    message << ": " << what;
    throw RobotDescriptionError(message.str());
}

RobotDescription::FixedJoint as_fixed(const UrdfJoint& joint) {
    return {joint.name, joint.parent_link, joint.child_link, joint.origin_xyz_m, joint.origin_rpy_rad};
}

JointDescription as_actuated(const UrdfJoint& joint, const ActuatorSpec& spec) {
    JointDescription out;
    out.name = joint.name;
    out.parent_link = joint.parent_link;
    out.child_link = joint.child_link;
    out.origin_xyz_m = joint.origin_xyz_m;
    out.origin_rpy_rad = joint.origin_rpy_rad;
    out.axis = joint.axis;
    out.lower_rad = joint.lower_rad;
    out.upper_rad = joint.upper_rad;
    out.velocity_limit_rad_s = joint.velocity_limit_rad_s;
    out.effort_limit_nm = joint.effort_limit_nm;
    out.peak_torque_nm = spec.peak_torque_nm;
    out.viscous_friction_nm_s_per_rad = spec.viscous_friction_nm_s_per_rad;
    out.coulomb_friction_nm = spec.coulomb_friction_nm;
    out.coulomb_smoothing_rad_s = spec.coulomb_smoothing_rad_s;
    out.encoder_counts_per_turn = spec.encoder_counts_per_turn;
    return out;
}

// The joints from the root to `tip`, root first.
// The joints from the root to `tip`. A chain longer than the tree has joints goes round a loop
// (a joint whose parent link is one of its descendants: the walk would never end), an error.
std::vector<const UrdfJoint*> chain_to(const std::filesystem::path& urdf_file, const UrdfTree& tree,
                                       const std::string& tip) {
    std::vector<const UrdfJoint*> chain;
    for (const UrdfJoint* joint = tree.parent_joint_of(tip); joint;
         joint = tree.parent_joint_of(joint->parent_link)) {
        if (chain.size() == tree.joints.size())
            fail(urdf_file, joint->line,
                 "the joints from '" + tip + "' towards the root go round a loop (joint '" + joint->name +
                     "' with parent link '" + joint->parent_link + "' is reached again); a URDF is a tree");
        chain.push_back(joint);
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
}

}  // namespace

RobotDescription load_robot_description(const std::filesystem::path& urdf_file,
                                        const std::filesystem::path& side_file) {
    const ActuatorFile side = robot_detail::read_actuator_file(side_file);
    const UrdfTree tree = robot_detail::read_urdf_tree(urdf_file);

    if (side.robot_name && *side.robot_name != tree.robot_name)
        fail(side_file, side.robot_line,
             "key 'robot': '" + *side.robot_name + "' does not match the robot name '" +
                 tree.robot_name + "' in " + urdf_file.string());
    if (std::none_of(tree.links.begin(), tree.links.end(),
                     [&](const LinkDescription& l) { return l.name == side.end_effector_link; }))
        fail(side_file, side.end_effector_line,
             "key 'end_effector_link': '" + side.end_effector_link + "' is not a link of " +
                 urdf_file.string());

    RobotDescription robot;
    robot.name = tree.robot_name;
    robot.base_link = tree.root_link;
    robot.links = tree.links;
    robot.end_effector_link = side.end_effector_link;
    robot.rated_payload_kg = side.rated_payload_kg;
    if (side.rated_payload_kg)
        robot.rated_payload_where = side_file.string() + ":" + std::to_string(side.rated_payload_line);

    std::map<std::string, const ActuatorSpec*> specs;
    for (const ActuatorSpec& spec : side.joints) specs.emplace(spec.joint_name, &spec);

    const std::vector<const UrdfJoint*> chain = chain_to(urdf_file, tree, side.end_effector_link);
    std::vector<std::string> chain_names;
    for (const UrdfJoint* joint : chain) {
        chain_names.push_back(joint->name);
        if (joint->type == UrdfJointType::fixed) {
            robot.fixed_joints.push_back(as_fixed(*joint));
            continue;
        }
        if (joint->type == UrdfJointType::other)
            fail(urdf_file, joint->line,
                 "joint '" + joint->name + "' is of type " + joint->type_name +
                     "; the chain from '" + tree.root_link + "' to '" + side.end_effector_link +
                     "' may hold only revolute, continuous and fixed joints");
        if (joint->has_mimic)
            fail(urdf_file, joint->line,
                 "joint '" + joint->name + "' has a <mimic> element; joints on the chain to '" +
                     side.end_effector_link + "' must be independent");
        const auto spec = specs.find(joint->name);
        if (spec == specs.end())
            fail(side_file, 0,
                 "missing key 'joints." + joint->name + "' (an actuated joint of " +
                     urdf_file.string() + ")");
        robot.joints.push_back(as_actuated(*joint, *spec->second));
    }
    if (robot.joints.empty())
        fail(urdf_file, 0,
             "no revolute or continuous joint between '" + tree.root_link + "' and '" +
                 side.end_effector_link + "'");

    // Joints off the chain (fingers, sensors, tools) are rigid: movable ones are held at zero.
    for (const UrdfJoint& joint : tree.joints) {
        if (std::find(chain_names.begin(), chain_names.end(), joint.name) != chain_names.end())
            continue;
        robot.fixed_joints.push_back(as_fixed(joint));
        if (joint.type != UrdfJointType::fixed) robot.locked_joints.push_back(joint.name);
    }

    for (const ActuatorSpec& spec : side.joints) {
        const bool actuated = std::any_of(robot.joints.begin(), robot.joints.end(),
                                          [&](const JointDescription& j) { return j.name == spec.joint_name; });
        if (!actuated) {
            std::string names;
            for (const JointDescription& j : robot.joints) names += (names.empty() ? "" : ", ") + j.name;
            fail(side_file, spec.line,
                 "key 'joints." + spec.joint_name + "': not an actuated joint on the chain from '" +
                     tree.root_link + "' to '" + side.end_effector_link + "' in " +
                     urdf_file.string() + " (those are: " + names + ")");
        }
    }

    if (side.home_q_rad.size() != robot.joints.size())
        fail(side_file, side.home_line,
             "key 'home_q_rad': expected " + std::to_string(robot.joints.size()) +
                 " joint angles (one per actuated joint), got " +
                 std::to_string(side.home_q_rad.size()));
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        const JointDescription& joint = robot.joints[j];
        const double q = side.home_q_rad[j];
        if ((joint.lower_rad && q < *joint.lower_rad) || (joint.upper_rad && q > *joint.upper_rad)) {
            std::ostringstream what;
            what << "key 'home_q_rad[" << j << "]': " << q << " rad is outside joint '" << joint.name
                 << "' limits [" << *joint.lower_rad << ", " << *joint.upper_rad << "] rad";
            fail(side_file, side.home_line, what.str());
        }
    }
    robot.home_q_rad = side.home_q_rad;
    return robot;
}

}  // namespace estbench

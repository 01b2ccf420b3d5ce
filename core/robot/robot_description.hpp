// A robot arm as estbench needs it: read from a URDF (urdfdom) plus a small side file for what
// URDF cannot hold. Plain data, no Simbody. C++17-compatible.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

struct LinkDescription {
    std::string name;
    double mass_kg = 0.0;
    std::array<double, 3> com_m{};  // in the link frame
    // Inertia about the COM in the link frame (kg·m²): ixx, iyy, izz, ixy, ixz, iyz.
    std::array<double, 6> inertia_kg_m2{};
};

// One actuated revolute joint, in chain order from the base.
struct JointDescription {
    std::string name;
    std::string parent_link;
    std::string child_link;
    std::array<double, 3> origin_xyz_m{};   // child joint frame in the parent link frame
    std::array<double, 3> origin_rpy_rad{}; // URDF fixed-axis roll, pitch, yaw
    std::array<double, 3> axis{0.0, 0.0, 1.0};
    std::optional<double> lower_rad;  // no limits: continuous joint
    std::optional<double> upper_rad;
    double velocity_limit_rad_s = 0.0;
    double effort_limit_nm = 0.0;     // the URDF's effort attribute
    // From the side file:
    double peak_torque_nm = 0.0;      // actuator saturation used by the simulation
    double viscous_friction_nm_s_per_rad = 0.0;
    double coulomb_friction_nm = 0.0;
    double coulomb_smoothing_rad_s = 0.01;  // tanh(qd / this) smooths the Coulomb term
    double encoder_counts_per_turn = 0.0;
};

struct RobotDescription {
    std::string name;
    std::string base_link;
    std::vector<LinkDescription> links;    // every link with mass, including fixed children
    std::vector<JointDescription> joints;  // the actuated chain, in order
    // Fixed joints (e.g. to the end effector, fingers): parent, child, origin.
    struct FixedJoint {
        std::string name, parent_link, child_link;
        std::array<double, 3> origin_xyz_m{};
        std::array<double, 3> origin_rpy_rad{};
    };
    std::vector<FixedJoint> fixed_joints;
    // Movable URDF joints off the base-to-end-effector chain (e.g. fingers): listed in
    // fixed_joints too, held rigid at their zero position.
    std::vector<std::string> locked_joints;
    std::string end_effector_link;          // the frame that IK and FK refer to
    std::vector<double> home_q_rad;         // named "home" configuration from the side file
    // The maker's rated payload (kg) from the side file, and "file:line" of it there, for the
    // scenario guard's message; absent when the side file does not give one.
    std::optional<double> rated_payload_kg;
    std::string rated_payload_where;

    std::size_t joint_count() const { return joints.size(); }
};

class RobotDescriptionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Reads the URDF with urdfdom and the side file (YAML); errors name the file and the element
// or key. Throws RobotDescriptionError.
RobotDescription load_robot_description(const std::filesystem::path& urdf_file,
                                        const std::filesystem::path& side_file);

}  // namespace estbench

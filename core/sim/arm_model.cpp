#include "sim/arm_model.hpp"

#include <map>
#include <string>

namespace estbench::sim_detail {
namespace {

using SimTK::Inertia;
using SimTK::MassProperties;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

Vec3 vec3(const std::array<double, 3>& v) { return Vec3(v[0], v[1], v[2]); }

Eigen::Vector3d eigen(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d eigen(const SimTK::Mat33& m) {
    Eigen::Matrix3d out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
    return out;
}

// Where a URDF link sits: on which Simbody body ("slot": 0 = Ground, j + 1 = the child of
// actuated joint j) and where its frame is in that body's frame.
struct Placement {
    std::size_t slot = 0;
    Transform X_slot_link;
};

// Sum of rigid pieces on one body, about the body origin.
struct MassSum {
    double mass_kg = 0.0;
    Vec3 first_moment_kg_m{0.0};
    Inertia inertia_about_origin{0.0};

    void add(double mass_kg_, const Vec3& com_m, const Inertia& inertia_about_com) {
        mass_kg += mass_kg_;
        first_moment_kg_m += mass_kg_ * com_m;
        inertia_about_origin += inertia_about_com.shiftFromMassCenter(com_m, mass_kg_);
    }
};

// Rotation taking the Pin's z axis onto the joint axis (identity for the usual +z).
Rotation axis_frame(const std::array<double, 3>& axis) {
    const Vec3 a = vec3(axis);
    if ((a - Vec3(0, 0, 1)).norm() < 1e-15) return Rotation();
    return Rotation(SimTK::UnitVec3(a), SimTK::ZAxis);
}

}  // namespace

Rotation rotation_from_rpy(const std::array<double, 3>& rpy_rad) {
    // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), i.e. fixed axes x, then y, then z.
    return Rotation(SimTK::SpaceRotationSequence, rpy_rad[0], SimTK::XAxis, rpy_rad[1], SimTK::YAxis,
                    rpy_rad[2], SimTK::ZAxis);
}

Transform transform_from_origin(const std::array<double, 3>& xyz_m, const std::array<double, 3>& rpy_rad) {
    return Transform(rotation_from_rpy(rpy_rad), vec3(xyz_m));
}

ArmModel::ArmModel(const RobotDescription& robot, const std::optional<PayloadSpec>& payload, bool gravity)
    : matter_(system_), forces_(system_) {
    if (robot.joints.empty()) throw SimulationError("robot '" + robot.name + "' has no actuated joint");
    if (payload && !(payload->mass_kg > 0.0 && payload->radius_m >= 0.0 && payload->height_m >= 0.0))
        throw SimulationError("payload: mass must be > 0 kg and radius, height >= 0 m");

    // Children of every link, in the order the description lists the joints.
    struct Edge {
        std::string child;
        Transform X_parent_child;  // at zero joint angle
        int actuated = -1;         // index into robot.joints, or -1 for a fixed joint
    };
    std::multimap<std::string, Edge> children;
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        const JointDescription& joint = robot.joints[j];
        children.emplace(joint.parent_link,
                         Edge{joint.child_link, transform_from_origin(joint.origin_xyz_m, joint.origin_rpy_rad),
                              static_cast<int>(j)});
    }
    for (const auto& joint : robot.fixed_joints)
        children.emplace(joint.parent_link,
                         Edge{joint.child_link, transform_from_origin(joint.origin_xyz_m, joint.origin_rpy_rad), -1});

    std::map<std::string, Placement> placement;
    std::vector<Placement> joint_parent(robot.joints.size());  // the parent link of each actuated joint
    std::vector<bool> joint_seen(robot.joints.size(), false);
    std::vector<std::string> pending{robot.base_link};
    placement[robot.base_link] = Placement{};
    while (!pending.empty()) {
        const std::string link = pending.back();
        pending.pop_back();
        const Placement here = placement[link];
        const auto range = children.equal_range(link);
        for (auto it = range.first; it != range.second; ++it) {
            const Edge& edge = it->second;
            if (placement.count(edge.child))
                throw SimulationError("link '" + edge.child + "' is reached twice: the joints do not form a tree");
            if (edge.actuated < 0) {
                placement[edge.child] = Placement{here.slot, here.X_slot_link * edge.X_parent_child};
            } else {
                const auto j = static_cast<std::size_t>(edge.actuated);
                joint_parent[j] = Placement{here.slot, here.X_slot_link * edge.X_parent_child};
                joint_seen[j] = true;
                placement[edge.child] = Placement{j + 1, Transform()};
            }
            pending.push_back(edge.child);
        }
    }
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        if (!joint_seen[j])
            throw SimulationError("joint '" + robot.joints[j].name + "' is not connected to the base link '" +
                                  robot.base_link + "'");
        if (joint_parent[j].slot > j)
            throw SimulationError("joint '" + robot.joints[j].name + "' is listed before the joint that carries it");
    }
    const auto ee = placement.find(robot.end_effector_link);
    if (ee == placement.end())
        throw SimulationError("end-effector link '" + robot.end_effector_link + "' is not connected to the base");
    if (ee->second.slot == 0)
        throw SimulationError("end-effector link '" + robot.end_effector_link + "' does not move");

    // Mass properties of every moving body: its own link plus everything welded to it.
    std::vector<MassSum> mass(robot.joints.size() + 1);
    for (const LinkDescription& link : robot.links) {
        const auto where = placement.find(link.name);
        if (where == placement.end() || where->second.slot == 0 || link.mass_kg <= 0.0) continue;
        const Transform& X = where->second.X_slot_link;
        const auto& I = link.inertia_kg_m2;
        const Inertia in_link(Vec3(I[0], I[1], I[2]), Vec3(I[3], I[4], I[5]));
        // reexpress(R_LS) turns an inertia in L into one in S.
        mass[where->second.slot].add(link.mass_kg, X * vec3(link.com_m), in_link.reexpress(~X.R()));
    }
    if (payload) {
        const double m = payload->mass_kg, r = payload->radius_m, h = payload->height_m;
        const double transverse = m * (3.0 * r * r + h * h) / 12.0;
        const Transform& X = ee->second.X_slot_link;
        mass[ee->second.slot].add(m, X * vec3(payload->offset_in_hand_m),
                                  Inertia(transverse, transverse, 0.5 * m * r * r).reexpress(~X.R()));
    }

    joints_.reserve(robot.joints.size());  // parent_body below may refer into joints_
    std::vector<ChainBody> chain(robot.joints.size());  // the same numbers, for ChainDynamics
    try {
        for (std::size_t j = 0; j < robot.joints.size(); ++j) {
            const MassSum& body = mass[j + 1];
            if (!(body.mass_kg > 0.0))
                throw SimulationError("the body moved by joint '" + robot.joints[j].name +
                                      "' has no mass (link '" + robot.joints[j].child_link +
                                      "' and the links fixed to it): it cannot be simulated");
            const MassProperties properties(body.mass_kg, body.first_moment_kg_m / body.mass_kg,
                                            body.inertia_about_origin);
            const Rotation R_axis = axis_frame(robot.joints[j].axis);
            const Placement& parent = joint_parent[j];
            SimTK::MobilizedBody& parent_body =
                parent.slot == 0 ? static_cast<SimTK::MobilizedBody&>(matter_.updGround())
                                 : static_cast<SimTK::MobilizedBody&>(joints_[parent.slot - 1]);
            const Transform X_parent_fixed = parent.X_slot_link * Transform(R_axis);
            joints_.emplace_back(parent_body, X_parent_fixed, SimTK::Body::Rigid(properties), Transform(R_axis));
            ChainBody& link = chain[j];
            link.parent = static_cast<int>(parent.slot) - 1;
            link.R_parent_fixed = eigen(X_parent_fixed.R().asMat33());
            link.p_parent_fixed_m = eigen(X_parent_fixed.p());
            link.R_mobilizer_body = eigen((~R_axis).asMat33());
            link.mass_kg = properties.getMass();
            link.com_m = eigen(properties.getMassCenter());
            link.inertia_about_origin_kg_m2 = eigen(properties.getInertia().toMat33());
        }
    } catch (const SimTK::Exception::Base& error) {
        throw SimulationError(std::string("robot '") + robot.name + "': Simbody rejected the model: " + error.what());
    }
    end_effector_body_ = joints_[ee->second.slot - 1];
    X_body_end_effector_ = ee->second.X_slot_link;
    if (gravity) gravity_.emplace(forces_, matter_, -SimTK::UnitVec3(SimTK::ZAxis), standard_gravity_m_s2);
    chain_ = std::make_unique<ChainDynamics>(std::move(chain), gravity ? standard_gravity_m_s2 : 0.0);
}

const SimTK::State& ArmModel::realize_topology() { return system_.realizeTopology(); }

void ArmModel::set_state(SimTK::State& state, double t_s, const double* q_rad, const double* u_rad_s) const {
    state.setTime(t_s);
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        joints_[j].setOneQ(state, SimTK::MobilizerQIndex(0), q_rad[j]);
        joints_[j].setOneU(state, SimTK::MobilizerUIndex(0), u_rad_s[j]);
    }
}

SimTK::Transform ArmModel::end_effector_pose(const SimTK::State& state) const {
    return end_effector_body_.getBodyTransform(state) * X_body_end_effector_;
}

void ArmModel::inverse_dynamics(const SimTK::State& state, const SimTK::Vector& udot, SimTK::Vector& tau) const {
    static const SimTK::Vector no_mobility_forces;
    static const SimTK::Vector_<SimTK::SpatialVec> no_body_forces;
    matter_.calcResidualForceIgnoringConstraints(state, no_mobility_forces,
                                                 gravity_ ? gravity_->getBodyForces(state) : no_body_forces,
                                                 udot, tau);
}

}  // namespace estbench::sim_detail

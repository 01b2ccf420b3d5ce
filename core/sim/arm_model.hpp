// Internal to core/sim: the Simbody multibody model of a RobotDescription. One Pin mobilizer per
// actuated joint, in chain order; links hanging on fixed (or held) joints are merged into the
// mass properties of the body they ride on; an optional payload is merged into the body that
// carries the end-effector link. Compiled as C++17 with -UNDEBUG (see CMakeLists.txt).
#pragma once

#include "robot/robot_description.hpp"
#include "sim/chain_dynamics.hpp"
#include "sim/simulation.hpp"

#include <Simbody.h>

#include <memory>
#include <optional>
#include <vector>

namespace estbench::sim_detail {

constexpr double standard_gravity_m_s2 = 9.80665;

SimTK::Rotation rotation_from_rpy(const std::array<double, 3>& rpy_rad);
SimTK::Transform transform_from_origin(const std::array<double, 3>& xyz_m,
                                       const std::array<double, 3>& rpy_rad);

class ArmModel {
public:
    // Throws SimulationError when the description cannot be simulated (e.g. a massless moving
    // body). Force elements beyond gravity are added by the caller before realize_topology().
    ArmModel(const RobotDescription& robot, const std::optional<PayloadSpec>& payload, bool gravity);
    ArmModel(const ArmModel&) = delete;
    ArmModel& operator=(const ArmModel&) = delete;

    std::size_t joint_count() const { return joints_.size(); }
    const SimTK::MobilizedBody::Pin& joint(std::size_t j) const { return joints_[j]; }
    // The body carrying the end-effector link, and the link's frame in that body.
    const SimTK::MobilizedBody& end_effector_body() const { return end_effector_body_; }
    const SimTK::Transform& end_effector_in_body() const { return X_body_end_effector_; }
    bool has_gravity() const { return gravity_.has_value(); }
    const SimTK::Force::Gravity& gravity() const { return *gravity_; }

    SimTK::MultibodySystem& system() { return system_; }
    const SimTK::MultibodySystem& system() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
    SimTK::GeneralForceSubsystem& forces() { return forces_; }

    // Realizes the topology; returns the default state (all q = 0, u = 0).
    const SimTK::State& realize_topology();

    // Sets t, q (rad) and u (rad/s) of a state of this model: the Pin mobilizers' q and u are the
    // joint angles and speeds, in chain order.
    void set_state(SimTK::State& state, double t_s, const double* q_rad, const double* u_rad_s) const;

    // End-effector pose in Ground (the URDF root frame); state realized to Position.
    SimTK::Transform end_effector_pose(const SimTK::State& state) const;

    // The same model's dynamics computed without Simbody (for dense truth reports). Not shared
    // between threads: it keeps the configuration last set.
    ChainDynamics& chain() const { return *chain_; }

    // Generalized forces (N·m) that produce udot at the state's q, u with gravity (if the model
    // has it) and no other force: M(q) udot + c(q, u) - g(q). Needs Stage::Velocity.
    void inverse_dynamics(const SimTK::State& state, const SimTK::Vector& udot, SimTK::Vector& tau) const;

private:
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    std::optional<SimTK::Force::Gravity> gravity_;
    std::vector<SimTK::MobilizedBody::Pin> joints_;
    SimTK::MobilizedBody end_effector_body_;
    SimTK::Transform X_body_end_effector_;
    std::unique_ptr<ChainDynamics> chain_;
};

}  // namespace estbench::sim_detail

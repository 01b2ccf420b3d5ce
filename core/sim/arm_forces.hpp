// Internal to core/sim: the force elements the simulation adds to an ArmModel: joint friction and
// the computed-torque controller with saturated actuators.
#pragma once

#include "robot/robot_description.hpp"
#include "sim/arm_model.hpp"
#include "trajectory/reference_trajectory.hpp"

#include <Simbody.h>

#include <vector>

namespace estbench::sim_detail {

// Friction torque (N·m, opposing motion) of one joint at speed u: b u + Fc tanh(u / v_s).
double friction_torque_nm(const JointDescription& joint, double u_rad_s);

// Viscous plus smoothed Coulomb friction on every actuated joint.
class JointFriction : public SimTK::Force::Custom::Implementation {
public:
    JointFriction(const ArmModel& model, std::vector<JointDescription> joints);
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

private:
    const ArmModel& model_;
    std::vector<JointDescription> joints_;
};

struct ControllerSettings {
    double natural_frequency_rad_s = 60.0;
    double friction_compensation = 0.0;  // fraction of the friction model fed forward
};

// tau = sat( M(q) (qdd_ref + Kp e + Kd edot) + c(q, u) - g(q) + k friction(qd_ref) ), with the
// inverse dynamics of the controller's own model: the arm without any payload. When the plant
// carries no payload, its own model is the controller's (controller_model == nullptr).
// Each instance serves one plant and is not shared between threads.
class ComputedTorqueController : public SimTK::Force::Custom::Implementation {
public:
    ComputedTorqueController(ArmModel& plant, std::vector<JointDescription> joints,
                             const ReferenceTrajectory& reference, ControllerSettings settings,
                             const ArmModel* controller_model);
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
    void realizeTopology(SimTK::State& state) const override;

    // The saturated actuator torques (N·m) applied in `state`; needs Stage::Dynamics.
    const SimTK::Vector& applied_torque(const SimTK::State& state) const;

    // The same torques at (t, q, u) without Simbody: the same law, the inverse dynamics by the
    // controller model's ChainDynamics (whose configuration this sets to q).
    void torque_at(double t_s, const double* q_rad, const double* u_rad_s, double* tau_nm) const;

private:
    // Adds the friction feed-forward at the reference velocity (set by the last reference
    // evaluation) to joint j's inverse-dynamics torque and saturates it.
    double saturate(std::size_t j, double tau_nm) const;

    ArmModel& plant_;
    std::vector<JointDescription> joints_;
    const ReferenceTrajectory& reference_;
    ControllerSettings settings_;
    const ArmModel* controller_model_;
    mutable SimTK::State controller_state_;  // scratch, when controller_model_ is set
    mutable SimTK::CacheEntryIndex torque_entry_;
    mutable std::vector<double> q_ref_, qd_ref_, qdd_ref_, desired_udot_;
    mutable SimTK::Vector udot_desired_, tau_;
};

}  // namespace estbench::sim_detail

// Internal to core/sim: one simulated plant (the arm, or the arm holding the payload) with its
// force elements, its integrator and a scratch State for reports inside integrator steps.
#pragma once

#include "sim/arm_forces.hpp"
#include "sim/arm_model.hpp"
#include "sim/simulation.hpp"

#include <Simbody.h>

#include <memory>
#include <optional>

namespace estbench::sim_detail {

struct Plant {
    std::unique_ptr<ArmModel> model;
    const ComputedTorqueController* controller = nullptr;  // owned by the force subsystem; null without control
    std::vector<JointDescription> friction_joints;  // the joints' friction models; empty without friction
    SimTK::State scratch;
    std::unique_ptr<SimTK::Integrator> integrator;
    std::vector<double> applied_nm;  // scratch for computed_accelerations
};

// `controller_model`: the controller's own model of the arm when it differs from the plant's
// (the plant holds a payload the controller does not know about); null otherwise.
std::unique_ptr<Plant> build_plant(const RobotDescription& robot, const std::optional<PayloadSpec>& payload,
                                   const SimulationOptions& options, const ReferenceTrajectory& reference,
                                   const ArmModel* controller_model);

// u-dot (rad/s^2) and, when controlled, the actuator torques (N·m) at (t, q, u): the forces of
// the plant's force elements (gravity, friction, the controller) with ChainDynamics in place of
// a Simbody realize; agrees with realizing a State to Stage::Acceleration to rounding.
void computed_accelerations(Plant& plant, double t_s, const double* q_rad, const double* u_rad_s,
                            double* udot_rad_s2, double* torque_nm);

}  // namespace estbench::sim_detail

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
    SimTK::State scratch;
    std::unique_ptr<SimTK::Integrator> integrator;
};

// `controller_model`: the controller's own model of the arm when it differs from the plant's
// (the plant holds a payload the controller does not know about); null otherwise.
std::unique_ptr<Plant> build_plant(const RobotDescription& robot, const std::optional<PayloadSpec>& payload,
                                   const SimulationOptions& options, const ReferenceTrajectory& reference,
                                   const ArmModel* controller_model);

}  // namespace estbench::sim_detail

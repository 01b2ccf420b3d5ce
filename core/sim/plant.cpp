#include "sim/plant.hpp"

namespace estbench::sim_detail {

namespace {
// See IntegratorKind: keeps BDF's error estimate honest on polynomial motions.
constexpr double bdf_max_step_s = 0.01;
}  // namespace

std::unique_ptr<Plant> build_plant(const RobotDescription& robot, const std::optional<PayloadSpec>& payload,
                                   const SimulationOptions& options, const ReferenceTrajectory& reference,
                                   const ArmModel* controller_model) {
    auto plant = std::make_unique<Plant>();
    plant->model = std::make_unique<ArmModel>(robot, payload, options.gravity);
    if (options.friction)
        SimTK::Force::Custom(plant->model->forces(), new JointFriction(*plant->model, robot.joints));
    if (options.control) {
        auto* controller = new ComputedTorqueController(
            *plant->model, robot.joints, reference,
            ControllerSettings{options.controller_natural_frequency_rad_s,
                               options.friction ? options.friction_compensation : 0.0},
            controller_model);
        SimTK::Force::Custom(plant->model->forces(), controller);  // the subsystem owns it
        plant->controller = controller;
    }
    plant->scratch = plant->model->realize_topology();
    switch (options.integrator) {
        case IntegratorKind::cpodes_bdf:
            plant->integrator = std::make_unique<SimTK::CPodesIntegrator>(plant->model->system(), SimTK::CPodes::BDF,
                                                                          SimTK::CPodes::Newton);
            plant->integrator->setMaximumStepSize(bdf_max_step_s);
            break;
        case IntegratorKind::runge_kutta_merson:
            plant->integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(plant->model->system());
            break;
    }
    plant->integrator->setAccuracy(options.accuracy);
    plant->integrator->setReturnEveryInternalStep(true);
    // Steps end exactly where stepTo() is asked to stop; without this CPodes steps past a
    // report time and returns an interpolated copy of the State.
    plant->integrator->setAllowInterpolation(false);
    return plant;
}

}  // namespace estbench::sim_detail

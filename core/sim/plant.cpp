#include "sim/plant.hpp"

#include <algorithm>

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
    if (options.friction) {
        SimTK::Force::Custom(plant->model->forces(), new JointFriction(*plant->model, robot.joints));
        plant->friction_joints = robot.joints;
    }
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
    plant->applied_nm.assign(robot.joints.size(), 0.0);
    return plant;
}

void computed_accelerations(Plant& plant, double t_s, const double* q_rad, const double* u_rad_s,
                            double* udot_rad_s2, double* torque_nm) {
    std::vector<double>& applied = plant.applied_nm;
    if (plant.controller) {
        plant.controller->torque_at(t_s, q_rad, u_rad_s, torque_nm);
        std::copy(torque_nm, torque_nm + applied.size(), applied.begin());
    } else {
        std::fill(applied.begin(), applied.end(), 0.0);
    }
    for (std::size_t j = 0; j < plant.friction_joints.size(); ++j)
        applied[j] -= friction_torque_nm(plant.friction_joints[j], u_rad_s[j]);
    ChainDynamics& chain = plant.model->chain();
    chain.set_configuration(q_rad);
    chain.forward_dynamics(u_rad_s, applied.data(), udot_rad_s2);
}

}  // namespace estbench::sim_detail

#include "sim/arm_forces.hpp"

#include <algorithm>
#include <cmath>

namespace estbench::sim_detail {

double friction_torque_nm(const JointDescription& joint, double u_rad_s) {
    return joint.viscous_friction_nm_s_per_rad * u_rad_s +
           joint.coulomb_friction_nm * std::tanh(u_rad_s / joint.coulomb_smoothing_rad_s);
}

JointFriction::JointFriction(const ArmModel& model, std::vector<JointDescription> joints)
    : model_(model), joints_(std::move(joints)) {}

void JointFriction::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        const SimTK::MobilizedBody::Pin& pin = model_.joint(j);
        const double u = pin.getRate(state);
        pin.applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), -friction_torque_nm(joints_[j], u),
                                  mobility_forces);
    }
}

ComputedTorqueController::ComputedTorqueController(ArmModel& plant, std::vector<JointDescription> joints,
                                                   const ReferenceTrajectory& reference,
                                                   ControllerSettings settings, const ArmModel* controller_model)
    : plant_(plant),
      joints_(std::move(joints)),
      reference_(reference),
      settings_(settings),
      controller_model_(controller_model),
      q_ref_(joints_.size()),
      qd_ref_(joints_.size()),
      qdd_ref_(joints_.size()),
      desired_udot_(joints_.size()) {
    if (controller_model_) controller_state_ = controller_model_->system().getDefaultState();
}

void ComputedTorqueController::realizeTopology(SimTK::State& state) const {
    torque_entry_ = state.allocateCacheEntry(plant_.forces().getMySubsystemIndex(), SimTK::Stage::Dynamics,
                                             new SimTK::Value<SimTK::Vector>(SimTK::Vector(int(joints_.size()), 0.0)));
}

const SimTK::Vector& ComputedTorqueController::applied_torque(const SimTK::State& state) const {
    return SimTK::Value<SimTK::Vector>::downcast(
        state.getCacheEntry(plant_.forces().getMySubsystemIndex(), torque_entry_));
}

void ComputedTorqueController::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                                         SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
    const std::size_t n = joints_.size();
    reference_.evaluate(state.getTime(), q_ref_.data(), qd_ref_.data(), qdd_ref_.data());
    const double wn = settings_.natural_frequency_rad_s;
    const double kp = wn * wn, kd = 2.0 * wn;

    udot_desired_.resize(int(n));
    for (std::size_t j = 0; j < n; ++j) {
        const SimTK::MobilizedBody::Pin& pin = plant_.joint(j);
        const double e = q_ref_[j] - pin.getAngle(state);
        const double edot = qd_ref_[j] - pin.getRate(state);
        udot_desired_[int(j)] = qdd_ref_[j] + kp * e + kd * edot;
    }

    if (controller_model_) {
        // The controller's model: the same arm without the payload, at the plant's q and u.
        controller_state_.setTime(state.getTime());
        controller_state_.updQ() = state.getQ();
        controller_state_.updU() = state.getU();
        controller_model_->system().realize(controller_state_, SimTK::Stage::Velocity);
        controller_model_->inverse_dynamics(controller_state_, udot_desired_, tau_);
    } else {
        plant_.inverse_dynamics(state, udot_desired_, tau_);
    }

    SimTK::Vector& applied = SimTK::Value<SimTK::Vector>::updDowncast(
        state.updCacheEntry(plant_.forces().getMySubsystemIndex(), torque_entry_));
    for (std::size_t j = 0; j < n; ++j) {
        const double tau = saturate(j, tau_[int(j)]);
        applied[int(j)] = tau;
        plant_.joint(j).applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), tau, mobility_forces);
    }
}

double ComputedTorqueController::saturate(std::size_t j, double tau_nm) const {
    if (settings_.friction_compensation != 0.0)
        tau_nm += settings_.friction_compensation * friction_torque_nm(joints_[j], qd_ref_[j]);
    const double limit = joints_[j].peak_torque_nm;
    return std::clamp(tau_nm, -limit, limit);
}

void ComputedTorqueController::torque_at(double t_s, const double* q_rad, const double* u_rad_s,
                                         double* tau_nm) const {
    const std::size_t n = joints_.size();
    reference_.evaluate(t_s, q_ref_.data(), qd_ref_.data(), qdd_ref_.data());
    const double wn = settings_.natural_frequency_rad_s;
    const double kp = wn * wn, kd = 2.0 * wn;
    for (std::size_t j = 0; j < n; ++j)
        desired_udot_[j] = qdd_ref_[j] + kp * (q_ref_[j] - q_rad[j]) + kd * (qd_ref_[j] - u_rad_s[j]);
    ChainDynamics& chain = (controller_model_ ? *controller_model_ : plant_).chain();
    chain.set_configuration(q_rad);
    chain.inverse_dynamics(u_rad_s, desired_udot_.data(), tau_nm);
    for (std::size_t j = 0; j < n; ++j) tau_nm[j] = saturate(j, tau_nm[j]);
}

}  // namespace estbench::sim_detail

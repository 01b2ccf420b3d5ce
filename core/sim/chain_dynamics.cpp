#include "sim/chain_dynamics.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace estbench::sim_detail {

ChainDynamics::ChainDynamics(std::vector<ChainBody> bodies, double gravity_m_s2)
    : bodies_(std::move(bodies)), gravity_m_s2_(gravity_m_s2) {
    const std::size_t n = bodies_.size();
    for (std::size_t i = 0; i < n; ++i)
        if (bodies_[i].parent >= static_cast<int>(i))
            throw std::invalid_argument("ChainDynamics: a body's parent must come before it");
    axis_in_body_.resize(n);
    for (std::size_t i = 0; i < n; ++i) axis_in_body_[i] = bodies_[i].R_mobilizer_body.transpose().col(2);
    configuration_q_rad_.assign(n, std::nan(""));  // matches no q: the first call computes
    R_body_parent_.assign(n, Eigen::Matrix3d::Identity());
    p_parent_body_m_.assign(n, Eigen::Vector3d::Zero());
    for (auto* v : {&omega_, &alpha_, &accel_, &force_, &moment_, &composite_first_moment_})
        v->assign(n, Eigen::Vector3d::Zero());
    composite_mass_.assign(n, 0.0);
    composite_inertia_.assign(n, Eigen::Matrix3d::Zero());
    mass_matrix_.setZero(Eigen::Index(n), Eigen::Index(n));
    cholesky_ = Eigen::LLT<Eigen::MatrixXd>(Eigen::Index(n));
    rhs_.setZero(Eigen::Index(n));
    bias_.assign(n, 0.0);
}

void ChainDynamics::set_configuration(const double* q_rad) {
    // The controller and the plant often ask for the same q in a row.
    if (std::equal(q_rad, q_rad + bodies_.size(), configuration_q_rad_.begin())) return;
    std::copy(q_rad, q_rad + bodies_.size(), configuration_q_rad_.begin());
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        const ChainBody& b = bodies_[i];
        const double c = std::cos(q_rad[i]), s = std::sin(q_rad[i]);
        Eigen::Matrix3d rz;
        rz << c, -s, 0, s, c, 0, 0, 0, 1;
        R_body_parent_[i] = (b.R_parent_fixed * rz * b.R_mobilizer_body).transpose();
        p_parent_body_m_[i] = b.p_parent_fixed_m;  // M's origin is F's and B's
    }
}

void ChainDynamics::inverse_dynamics(const double* u_rad_s, const double* udot_rad_s2, double* tau_nm) {
    const std::size_t n = bodies_.size();
    // Gravity as an upward acceleration of the ground (Featherstone's trick).
    const Eigen::Vector3d ground_accel(0.0, 0.0, gravity_m_s2_);
    for (std::size_t i = 0; i < n; ++i) {
        const ChainBody& b = bodies_[i];
        const Eigen::Matrix3d& R = R_body_parent_[i];
        const Eigen::Vector3d& p = p_parent_body_m_[i];
        const Eigen::Vector3d& h = axis_in_body_[i];
        const Eigen::Vector3d joint_rate = h * u_rad_s[i];
        if (b.parent < 0) {
            omega_[i] = joint_rate;
            alpha_[i] = h * udot_rad_s2[i];
            accel_[i] = R * ground_accel;
        } else {
            const auto k = std::size_t(b.parent);
            omega_[i] = R * omega_[k] + joint_rate;
            alpha_[i] = R * alpha_[k] + h * udot_rad_s2[i] + omega_[i].cross(joint_rate);
            accel_[i] = R * (accel_[k] + alpha_[k].cross(p) + omega_[k].cross(omega_[k].cross(p)));
        }
        const Eigen::Vector3d& w = omega_[i];
        force_[i] = b.mass_kg * (accel_[i] + alpha_[i].cross(b.com_m) + w.cross(w.cross(b.com_m)));
        moment_[i] = b.inertia_about_origin_kg_m2 * alpha_[i] + w.cross(b.inertia_about_origin_kg_m2 * w) +
                     b.mass_kg * b.com_m.cross(accel_[i]);
    }
    for (std::size_t i = n; i-- > 0;) {
        tau_nm[i] = axis_in_body_[i].dot(moment_[i]);
        if (bodies_[i].parent < 0) continue;
        const auto k = std::size_t(bodies_[i].parent);
        const Eigen::Vector3d f = R_body_parent_[i].transpose() * force_[i];
        force_[k] += f;
        moment_[k] += R_body_parent_[i].transpose() * moment_[i] + p_parent_body_m_[i].cross(f);
    }
}

const Eigen::MatrixXd& ChainDynamics::mass_matrix() {
    const std::size_t n = bodies_.size();
    mass_matrix_.setZero();  // bodies on different branches do not couple
    for (std::size_t i = 0; i < n; ++i) {
        composite_mass_[i] = bodies_[i].mass_kg;
        composite_first_moment_[i] = bodies_[i].mass_kg * bodies_[i].com_m;
        composite_inertia_[i] = bodies_[i].inertia_about_origin_kg_m2;
    }
    // Each composite body (a body and all it carries) moved into its parent's frame, about the
    // parent's origin: I_P = R I R^T + m (|p|^2 E - p p^T) + 2 (p.s) E - p s^T - s p^T.
    for (std::size_t i = n; i-- > 0;) {
        if (bodies_[i].parent < 0) continue;
        const auto k = std::size_t(bodies_[i].parent);
        const Eigen::Matrix3d R_PB = R_body_parent_[i].transpose();
        const Eigen::Vector3d& p = p_parent_body_m_[i];
        const double m = composite_mass_[i];
        const Eigen::Vector3d s = R_PB * composite_first_moment_[i];
        composite_inertia_[k] += R_PB * composite_inertia_[i] * R_PB.transpose() +
                                 (m * p.squaredNorm() + 2.0 * p.dot(s)) * Eigen::Matrix3d::Identity() -
                                 m * p * p.transpose() - p * s.transpose() - s * p.transpose();
        composite_first_moment_[k] += s + m * p;
        composite_mass_[k] += m;
    }
    // Column i: the force a unit u-dot of joint i needs, carried down to the ground.
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d& h = axis_in_body_[i];
        Eigen::Vector3d f = h.cross(composite_first_moment_[i]);
        Eigen::Vector3d moment = composite_inertia_[i] * h;
        mass_matrix_(Eigen::Index(i), Eigen::Index(i)) = h.dot(moment);
        for (std::size_t j = i; bodies_[j].parent >= 0;) {
            const Eigen::Matrix3d R_PB = R_body_parent_[j].transpose();
            f = R_PB * f;
            moment = R_PB * moment + p_parent_body_m_[j].cross(f);
            j = std::size_t(bodies_[j].parent);
            const double m_ji = axis_in_body_[j].dot(moment);
            mass_matrix_(Eigen::Index(j), Eigen::Index(i)) = m_ji;
            mass_matrix_(Eigen::Index(i), Eigen::Index(j)) = m_ji;
        }
    }
    return mass_matrix_;
}

void ChainDynamics::forward_dynamics(const double* u_rad_s, const double* tau_nm, double* udot_rad_s2) {
    const std::size_t n = bodies_.size();
    rhs_.setZero();  // bias: the inverse dynamics at zero u-dot
    inverse_dynamics(u_rad_s, rhs_.data(), bias_.data());
    for (std::size_t i = 0; i < n; ++i) rhs_[Eigen::Index(i)] = tau_nm[i] - bias_[i];
    cholesky_.compute(mass_matrix());
    Eigen::Map<Eigen::VectorXd>(udot_rad_s2, Eigen::Index(n)) = cholesky_.solve(rhs_);
}

}  // namespace estbench::sim_detail

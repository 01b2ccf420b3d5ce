// Internal to core/sim: the rigid-body dynamics of the arm model (a tree of Pin joints) computed
// directly, without Simbody: recursive Newton-Euler inverse dynamics and a composite-rigid-body
// mass matrix with a Cholesky solve for forward dynamics. It holds the very numbers ArmModel
// gives Simbody (frames, axes, mass properties, gravity) and follows Simbody's Pin convention,
// so u-dot agrees with a Simbody realize to rounding (tests/sim/test_chain_dynamics.cpp); it
// costs ~1-2 us per state where a realize costs 15-19 us, which is what lets the truth report
// realized u-dot at 10 kHz (docs/simulation.md). Eigen only: no Simbody header here.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace estbench::sim_detail {

// One body moved by a Pin joint. Frames as in Simbody: F is fixed in the parent body, M in this
// body (B); the joint turns M about F's z axis by q, their origins coincide, so that the
// parent-to-body transform is X_PB(q) = X_PF * Rz(q) * X_MB.
struct ChainBody {
    int parent = -1;                             // index of the parent body, -1 for ground
    Eigen::Matrix3d R_parent_fixed = Eigen::Matrix3d::Identity();  // F's axes in the parent's
    Eigen::Vector3d p_parent_fixed_m = Eigen::Vector3d::Zero();    // F's origin in the parent (m)
    Eigen::Matrix3d R_mobilizer_body = Eigen::Matrix3d::Identity();  // B's axes in M (M at B's origin)
    double mass_kg = 0.0;
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  // in B
    Eigen::Matrix3d inertia_about_origin_kg_m2 = Eigen::Matrix3d::Zero();  // about B's origin, in B
};

class ChainDynamics {
public:
    // Bodies in an order where each parent comes before its children. Gravity pulls along the
    // ground's -z with `gravity_m_s2` (0: none).
    ChainDynamics(std::vector<ChainBody> bodies, double gravity_m_s2);

    std::size_t size() const { return bodies_.size(); }

    // Joint angles (rad) the following calls use; computes every body's pose in its parent.
    void set_configuration(const double* q_rad);

    // tau = M(q) udot + c(q, u) - g(q) (N·m): the generalized forces that give `udot` with
    // gravity and nothing else acting. Uses the last set_configuration.
    void inverse_dynamics(const double* u_rad_s, const double* udot_rad_s2, double* tau_nm);

    // u-dot (rad/s^2) under the applied joint torques `tau_nm` (plus gravity). Uses the last
    // set_configuration.
    void forward_dynamics(const double* u_rad_s, const double* tau_nm, double* udot_rad_s2);

    // M(q) for the last set_configuration.
    const Eigen::MatrixXd& mass_matrix();

private:
    std::vector<ChainBody> bodies_;
    std::vector<Eigen::Vector3d> axis_in_body_;  // the joint axis (F's z) in B: constant
    double gravity_m_s2_;
    std::vector<double> configuration_q_rad_;  // the q of the poses below
    // Per body, for the current q: R_BP (parent axes to body axes) and B's origin in P.
    std::vector<Eigen::Matrix3d> R_body_parent_;
    std::vector<Eigen::Vector3d> p_parent_body_m_;
    // Recursion scratch, per body, in its own frame.
    std::vector<Eigen::Vector3d> omega_, alpha_, accel_, force_, moment_;
    // Composite bodies for the mass matrix: mass, first moment and inertia about B's origin.
    std::vector<double> composite_mass_;
    std::vector<Eigen::Vector3d> composite_first_moment_;
    std::vector<Eigen::Matrix3d> composite_inertia_;
    Eigen::MatrixXd mass_matrix_;
    Eigen::LLT<Eigen::MatrixXd> cholesky_;
    Eigen::VectorXd rhs_;
    std::vector<double> bias_;
};

}  // namespace estbench::sim_detail

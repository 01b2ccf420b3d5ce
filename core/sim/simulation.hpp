// The ground-truth simulation's public interface. Only core/sim/*.cpp include Simbody; nothing
// here names a Simbody type. C++17-compatible.
#pragma once

#include "robot/robot_description.hpp"
#include "series/kinematic_series.hpp"
#include "trajectory/reference_trajectory.hpp"

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// A rigid payload (e.g. the 0.3 kg cylinder), held in the hand between a grasp and a release.
struct PayloadSpec {
    double mass_kg = 0.3;
    double radius_m = 0.03;       // solid cylinder, axis along the hand frame's z
    double height_m = 0.10;
    std::array<double, 3> offset_in_hand_m{0.0, 0.0, 0.0};  // COM in the end-effector frame
};

// The payload becomes attached (grasp) or detached (release) at time_s, as an event in the
// simulation.
struct PayloadEvent {
    double time_s = 0.0;
    bool attach = true;
};

// Simbody's error-controlled integrators. CPodes BDF (variable order 1-5, Newton iteration)
// is the default: the smoothed Coulomb friction is stiff near zero speed, where explicit
// Runge-Kutta-Merson has to take ~1 ms steps; on the pick-and-place motion BDF needs 4x fewer
// steps for the same accuracy. Its steps are capped at 10 ms: on a motion that is exactly a
// polynomial (a minimum-jerk move tracked by an exact model) BDF's error estimate vanishes and
// uncapped steps let errors grow to 1e-5 rad.
enum class IntegratorKind { cpodes_bdf, runge_kutta_merson };

// How u-dot is obtained at report times that fall inside an integrator step (q and u there are
// always the cubic Hermite interpolant of the step's ends):
//   realized:     u-dot of the interpolated state from the model's equations of motion, computed
//                 by ChainDynamics (recursive Newton-Euler and the composite-body mass matrix,
//                 ~1-2 us per report); exact for that state, the same as realized_by_simbody to
//                 rounding (tests/sim/test_chain_dynamics.cpp).
//   realized_by_simbody: Simbody realizes the interpolated state to Stage::Acceleration, one
//                 realize (~15-25 us with Debian's Simbody) per report: the reference.
//   interpolated: u-dot is realized at every step end only (the integrator needs it there
//                 anyway) and interpolated between them by a cubic through the four nearest
//                 step ends; free, with a small interpolation error (measured and bounded in
//                 tests/sim/test_truth_acceleration.cpp). Torques are interpolated the same way.
// Reports that coincide with step ends are exact in both modes.
enum class AccelerationReports { realized, realized_by_simbody, interpolated };

struct SimulationOptions {
    double report_rate_hz = 10000.0;  // truth reported at k / report_rate_hz exactly, k = 0, 1, ...
    double duration_s = 0.0;          // 0: the reference trajectory's duration
    double accuracy = 1e-8;           // Simbody integrator accuracy (relative)
    bool control = true;              // false: no actuator torques (free swing)
    bool friction = true;             // false: no joint friction
    bool gravity = true;
    std::vector<double> initial_q_rad;   // empty: the reference at t = 0
    std::vector<double> initial_qd_rad_s;  // empty: the reference at t = 0 (zeros if no control)
    std::optional<PayloadSpec> payload;
    std::vector<PayloadEvent> payload_events;  // sorted by time
    IntegratorKind integrator = IntegratorKind::cpodes_bdf;
    AccelerationReports acceleration_reports = AccelerationReports::realized;
    // Computed-torque controller: desired acceleration qdd_ref + Kp e + Kd edot with
    // Kp = wn^2, Kd = 2 wn (critically damped error dynamics if the model were exact).
    double controller_natural_frequency_rad_s = 60.0;
    // The controller feeds forward this fraction of the side file's friction, evaluated at the
    // reference velocity (the real friction acts at the actual velocity): 0 = none, 1 = all.
    // Only used when `friction` is on.
    double friction_compensation = 0.8;
    // true: every report time is also an integrator step end (no interpolation; slower, since
    // steps can be no longer than the report period). false: the integrator takes its own
    // steps and q, u at reports inside a step are the cubic Hermite interpolant of the step's
    // ends (Simbody's own dense output for its Runge-Kutta integrators); see
    // AccelerationReports for u-dot there.
    bool report_at_step_ends = false;
    bool record_energy = false;  // fill SimulationResult::mechanical_energy_j
};

struct SimulationResult {
    KinematicSeries truth;            // q, u and u-dot (realized accelerations), no variances
    JointMatrix applied_torque_nm;    // actuator torques at each report, after saturation
    JointMatrix reference_q_rad;      // the reference at each report
    double max_tracking_error_rad = 0.0;  // max |q - q_ref| over all joints and reports
    long integrator_steps = 0;
    double wall_time_s = 0.0;
    // Kinetic + gravitational potential energy (J, zero height at the base frame origin) at each
    // report, when SimulationOptions::record_energy; it includes the payload while it is held.
    std::vector<double> mechanical_energy_j;
};

// Thrown for a model or options the simulation cannot run (message says what and why).
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Simulates the arm tracking `reference` with a computed-torque controller whose actuators
// saturate at the robot's peak torques. Deterministic. Throws SimulationError.
SimulationResult simulate(const RobotDescription& robot, const ReferenceTrajectory& reference,
                          const SimulationOptions& options);

// End-effector pose in the robot's base frame.
struct Pose {
    std::array<double, 3> position_m{};
    std::array<double, 9> rotation{};  // row-major 3x3
};

Pose forward_kinematics(const RobotDescription& robot, const std::vector<double>& q_rad);
// The same for many configurations, with one Simbody model (for a whole simulated path).
std::vector<Pose> forward_kinematics_path(const RobotDescription& robot,
                                          const std::vector<std::vector<double>>& q_rad);

// Joint angles that put the end effector at target.position_m (and, when match_orientation,
// at its rotation), starting from seed_q_rad and a few fixed restarts, and of the solutions
// found the one nearest seed_q_rad (largest joint change), so that a move and its reverse
// land on the same IK branch; std::nullopt when no solution within
// tolerance_m (and ~1e-3 rad of orientation) exists inside the joint limits.
std::optional<std::vector<double>> inverse_kinematics(const RobotDescription& robot,
                                                      const Pose& target,
                                                      const std::vector<double>& seed_q_rad,
                                                      bool match_orientation = true,
                                                      double tolerance_m = 1e-5);

// Inverse kinematics along a path of poses (position and orientation), each knot started
// from the previous knot's solution (the first from seed_q_rad), so that the solutions follow
// one IK branch; continuous joints stay on the turn nearest the previous knot. q_rad holds the
// solutions found; failed_knot, when set, is the first pose without a solution.
struct IkPathResult {
    std::vector<std::vector<double>> q_rad;
    std::optional<std::size_t> failed_knot;
};
IkPathResult inverse_kinematics_path(const RobotDescription& robot, const std::vector<Pose>& targets,
                                     const std::vector<double>& seed_q_rad, double tolerance_m = 1e-5);

// The same forward and inverse kinematics on Simbody models built once for `robot`, for a
// reader that asks many poses of one robot (a scenario's waypoints): building the model per
// call cost more than the kinematics. Answers are those of the free functions above, bit for
// bit, and they throw SimulationError as those do. Not shared between threads: it keeps the
// state last set.
class ArmKinematics {
public:
    explicit ArmKinematics(const RobotDescription& robot);
    ~ArmKinematics();
    ArmKinematics(const ArmKinematics&) = delete;
    ArmKinematics& operator=(const ArmKinematics&) = delete;

    const RobotDescription& robot() const;
    Pose forward(const std::vector<double>& q_rad);
    // A ball that holds every position the end effector can reach: centred on joint 1's
    // origin (fixed in the base frame), its radius the sum of the chain's fixed distances, from
    // each joint's origin to the next and from the last to the end effector. IK answers a target
    // beyond it at once (no solution can exist there), without the Assembler's restarts.
    struct ReachBall {
        std::array<double, 3> centre_m{};
        double radius_m = 0.0;
    };
    const ReachBall& reach();
    std::optional<std::vector<double>> inverse(const Pose& target, const std::vector<double>& seed_q_rad,
                                               bool match_orientation = true, double tolerance_m = 1e-5);
    IkPathResult inverse_path(const std::vector<Pose>& targets, const std::vector<double>& seed_q_rad,
                              double tolerance_m = 1e-5);

private:
    struct Models;
    std::unique_ptr<Models> models_;
};

// Joint torques (N·m) that hold the arm still at q_rad against gravity, with or without the
// payload in the hand: used by tests and by the realism report.
std::vector<double> gravity_torques(const RobotDescription& robot, const std::vector<double>& q_rad,
                                    const std::optional<PayloadSpec>& payload);

}  // namespace estbench

// forward_kinematics, inverse_kinematics and gravity_torques on the Simbody model.
#include "sim/simulation.hpp"

#include "sim/arm_model.hpp"

#include <cmath>
#include <sstream>

namespace estbench {
namespace {

using sim_detail::ArmModel;

void check_q(const RobotDescription& robot, const std::vector<double>& q_rad, const char* what) {
    if (q_rad.size() != robot.joint_count())
        throw SimulationError(std::string(what) + ": expected " + std::to_string(robot.joint_count()) +
                              " joint angles, got " + std::to_string(q_rad.size()));
}

Pose to_pose(const SimTK::Transform& X) {
    Pose pose;
    for (int i = 0; i < 3; ++i) {
        pose.position_m[std::size_t(i)] = X.p()[i];
        for (int j = 0; j < 3; ++j) pose.rotation[std::size_t(3 * i + j)] = X.R().asMat33()(i, j);
    }
    return pose;
}

SimTK::Transform to_transform(const Pose& pose) {
    SimTK::Mat33 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m(i, j) = pose.rotation[std::size_t(3 * i + j)];
    const auto& p = pose.position_m;
    // Re-orthonormalize: a hand-written target is rarely an exact rotation.
    return SimTK::Transform(SimTK::Rotation(m), SimTK::Vec3(p[0], p[1], p[2]));
}

SimTK::Transform pose_at(const ArmModel& model, SimTK::State& state, const std::vector<double>& q_rad) {
    const std::vector<double> zero(q_rad.size(), 0.0);
    model.set_state(state, 0.0, q_rad.data(), zero.data());
    model.system().realize(state, SimTK::Stage::Position);
    return model.end_effector_pose(state);
}

bool within_limits(const RobotDescription& robot, const std::vector<double>& q_rad) {
    for (std::size_t j = 0; j < q_rad.size(); ++j) {
        const JointDescription& joint = robot.joints[j];
        if (joint.lower_rad && q_rad[j] < *joint.lower_rad - 1e-12) return false;
        if (joint.upper_rad && q_rad[j] > *joint.upper_rad + 1e-12) return false;
    }
    return true;
}

std::vector<double> clamp_to_limits(const RobotDescription& robot, std::vector<double> q_rad) {
    for (std::size_t j = 0; j < q_rad.size(); ++j) {
        const JointDescription& joint = robot.joints[j];
        if (joint.lower_rad) q_rad[j] = std::max(q_rad[j], *joint.lower_rad);
        if (joint.upper_rad) q_rad[j] = std::min(q_rad[j], *joint.upper_rad);
    }
    return q_rad;
}

}  // namespace

Pose forward_kinematics(const RobotDescription& robot, const std::vector<double>& q_rad) {
    check_q(robot, q_rad, "forward_kinematics");
    ArmModel model(robot, std::nullopt, false);
    SimTK::State state = model.realize_topology();
    return to_pose(pose_at(model, state, q_rad));
}

std::vector<double> gravity_torques(const RobotDescription& robot, const std::vector<double>& q_rad,
                                    const std::optional<PayloadSpec>& payload) {
    check_q(robot, q_rad, "gravity_torques");
    ArmModel model(robot, payload, true);
    SimTK::State state = model.realize_topology();
    const std::vector<double> zero(q_rad.size(), 0.0);
    model.set_state(state, 0.0, q_rad.data(), zero.data());
    model.system().realize(state, SimTK::Stage::Velocity);
    SimTK::Vector tau;
    model.inverse_dynamics(state, SimTK::Vector(int(q_rad.size()), 0.0), tau);
    std::vector<double> out(q_rad.size());
    for (std::size_t j = 0; j < out.size(); ++j) out[j] = tau[int(j)];
    return out;
}

std::optional<std::vector<double>> inverse_kinematics(const RobotDescription& robot, const Pose& target,
                                                      const std::vector<double>& seed_q_rad,
                                                      bool match_orientation, double tolerance_m) {
    check_q(robot, seed_q_rad, "inverse_kinematics");
    constexpr double orientation_tolerance_rad = 1e-3;
    const std::size_t n = robot.joint_count();
    ArmModel model(robot, std::nullopt, false);
    SimTK::State state = model.realize_topology();
    const SimTK::Transform X_target = to_transform(target);

    // Simbody's Assembler: a marker at the end-effector origin (and an orientation sensor for
    // its frame), with the limited joints restricted to their ranges.
    SimTK::Assembler assembler(model.system());
    assembler.setAccuracy(1e-12);
    auto* markers = new SimTK::Markers();
    const auto marker = markers->addMarker("end_effector", model.end_effector_body(), model.end_effector_in_body().p());
    assembler.adoptAssemblyGoal(markers);
    SimTK::OrientationSensors* sensors = nullptr;
    SimTK::OrientationSensors::OSensorIx sensor;
    if (match_orientation) {
        sensors = new SimTK::OrientationSensors();
        sensor = sensors->addOSensor("end_effector", model.end_effector_body(), model.end_effector_in_body().R());
        assembler.adoptAssemblyGoal(sensors);
    }
    for (std::size_t j = 0; j < n; ++j) {
        const JointDescription& joint = robot.joints[j];
        if (joint.lower_rad && joint.upper_rad)
            assembler.restrictQ(model.joint(j).getMobilizedBodyIndex(), SimTK::MobilizerQIndex(0), *joint.lower_rad,
                                *joint.upper_rad);
    }
    assembler.initialize(state);
    markers->moveOneObservation(markers->getObservationIxForMarker(marker), X_target.p());
    if (sensors) sensors->moveOneObservation(sensors->getObservationIxForOSensor(sensor), X_target.R());

    // The seed first; then a few fixed restarts, since the Assembler is a local optimizer.
    std::vector<std::vector<double>> seeds{clamp_to_limits(robot, seed_q_rad)};
    if (robot.home_q_rad.size() == n) seeds.push_back(robot.home_q_rad);
    for (double offset : {0.5, -0.5, 1.0, -1.0}) {
        std::vector<double> shifted = seed_q_rad;
        for (std::size_t j = 0; j < n; ++j) shifted[j] += (j % 2 == 0 ? offset : -offset);
        seeds.push_back(clamp_to_limits(robot, shifted));
    }

    for (const std::vector<double>& seed : seeds) {
        const std::vector<double> zero(n, 0.0);
        model.set_state(state, 0.0, seed.data(), zero.data());
        try {
            assembler.assemble(state);
        } catch (const std::exception&) {
            continue;  // this start did not converge; try the next
        }
        std::vector<double> q(n);
        for (std::size_t j = 0; j < n; ++j) {
            q[j] = model.joint(j).getAngle(state);
            // Continuous joints: the turn nearest the seed.
            if (!robot.joints[j].lower_rad)
                q[j] -= 2.0 * SimTK::Pi * std::round((q[j] - seed_q_rad[j]) / (2.0 * SimTK::Pi));
        }
        if (!within_limits(robot, q)) continue;
        const SimTK::Transform X = pose_at(model, state, q);
        const double position_error_m = (X.p() - X_target.p()).norm();
        const double angle_error_rad = (~X.R() * X_target.R()).convertRotationToAngleAxis()[0];
        if (position_error_m <= tolerance_m &&
            (!match_orientation || std::abs(angle_error_rad) <= orientation_tolerance_rad))
            return q;
    }
    return std::nullopt;
}

}  // namespace estbench

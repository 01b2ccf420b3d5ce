// forward_kinematics, inverse_kinematics and gravity_torques on the Simbody model.
#include "sim/simulation.hpp"

#include "sim/arm_model.hpp"

#include <algorithm>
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
    return ArmKinematics(robot).forward(q_rad);  // checks q_rad
}

std::vector<Pose> forward_kinematics_path(const RobotDescription& robot,
                                         const std::vector<std::vector<double>>& q_rad) {
    ArmKinematics kinematics(robot);
    std::vector<Pose> poses;
    poses.reserve(q_rad.size());
    for (const std::vector<double>& q : q_rad) {
        check_q(robot, q, "forward_kinematics_path");
        poses.push_back(kinematics.forward(q));
    }
    return poses;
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

namespace {

// Simbody's Assembler set up once for a robot: a marker at the end-effector origin (and an
// orientation sensor for its frame), with the limited joints restricted to their ranges. One
// solver serves every knot of a path, so the Simbody system is built once, not per knot.
class IkSolver {
public:
    IkSolver(const RobotDescription& robot, bool match_orientation)
        : robot_(robot), model_(robot, std::nullopt, false), state_(model_.realize_topology()),
          assembler_(model_.system()), match_orientation_(match_orientation) {
        assembler_.setAccuracy(1e-12);
        markers_ = new SimTK::Markers();
        marker_ = markers_->addMarker("end_effector", model_.end_effector_body(), model_.end_effector_in_body().p());
        assembler_.adoptAssemblyGoal(markers_);
        if (match_orientation) {
            sensors_ = new SimTK::OrientationSensors();
            sensor_ = sensors_->addOSensor("end_effector", model_.end_effector_body(), model_.end_effector_in_body().R());
            assembler_.adoptAssemblyGoal(sensors_);
        }
        for (std::size_t j = 0; j < robot.joint_count(); ++j) {
            const JointDescription& joint = robot.joints[j];
            if (joint.lower_rad && joint.upper_rad)
                assembler_.restrictQ(model_.joint(j).getMobilizedBodyIndex(), SimTK::MobilizerQIndex(0),
                                     *joint.lower_rad, *joint.upper_rad);
        }
        assembler_.initialize(state_);
    }

    void set_target(const Pose& target) {
        target_ = to_transform(target);
        markers_->moveOneObservation(markers_->getObservationIxForMarker(marker_), target_.p());
        if (sensors_) sensors_->moveOneObservation(sensors_->getObservationIxForOSensor(sensor_), target_.R());
    }

    // A solution started from `seed`, its continuous joints on the turn nearest `near`; nullopt
    // when the Assembler does not converge within the limits and the tolerances.
    std::optional<std::vector<double>> solve_from(const std::vector<double>& seed, const std::vector<double>& near,
                                                  double tolerance_m) {
        const std::size_t n = robot_.joint_count();
        const std::vector<double> zero(n, 0.0);
        model_.set_state(state_, 0.0, seed.data(), zero.data());
        try {
            assembler_.assemble(state_);
        } catch (const std::exception&) {
            return std::nullopt;
        }
        std::vector<double> q(n);
        for (std::size_t j = 0; j < n; ++j) {
            q[j] = model_.joint(j).getAngle(state_);
            if (!robot_.joints[j].lower_rad)
                q[j] -= 2.0 * SimTK::Pi * std::round((q[j] - near[j]) / (2.0 * SimTK::Pi));
        }
        if (!within_limits(robot_, q)) return std::nullopt;
        const SimTK::Transform X = pose_at(model_, state_, q);
        const double position_error_m = (X.p() - target_.p()).norm();
        const double angle_error_rad = (~X.R() * target_.R()).convertRotationToAngleAxis()[0];
        constexpr double orientation_tolerance_rad = 1e-3;
        if (position_error_m <= tolerance_m &&
            (!match_orientation_ || std::abs(angle_error_rad) <= orientation_tolerance_rad))
            return q;
        return std::nullopt;
    }

private:
    const RobotDescription& robot_;
    ArmModel model_;
    SimTK::State state_;
    SimTK::Assembler assembler_;
    SimTK::Markers* markers_ = nullptr;  // owned by the assembler
    SimTK::Markers::MarkerIx marker_;
    SimTK::OrientationSensors* sensors_ = nullptr;
    SimTK::OrientationSensors::OSensorIx sensor_;
    SimTK::Transform target_;
    bool match_orientation_;
};

double largest_joint_change(const std::vector<double>& a, const std::vector<double>& b) {
    double largest = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) largest = std::max(largest, std::abs(a[j] - b[j]));
    return largest;
}

// The seed, then fixed restarts (the Assembler is a local optimizer); of the solutions found,
// the one nearest the seed (largest joint change), so that consecutive targets stay on one
// IK branch. A solution within 0.05 rad of the seed is taken at once: none can be nearer by much.
std::optional<std::vector<double>> nearest_solution(IkSolver& solver, const RobotDescription& robot,
                                                    const std::vector<double>& seed_q_rad, double tolerance_m) {
    const std::size_t n = robot.joint_count();
    std::vector<std::vector<double>> seeds{clamp_to_limits(robot, seed_q_rad)};
    if (robot.home_q_rad.size() == n) seeds.push_back(robot.home_q_rad);
    for (double offset : {0.5, -0.5, 1.0, -1.0}) {
        std::vector<double> shifted = seed_q_rad;
        for (std::size_t j = 0; j < n; ++j) shifted[j] += (j % 2 == 0 ? offset : -offset);
        seeds.push_back(clamp_to_limits(robot, shifted));
    }
    std::optional<std::vector<double>> best;
    double best_change = INFINITY;
    for (const std::vector<double>& seed : seeds) {
        std::optional<std::vector<double>> q = solver.solve_from(seed, seed_q_rad, tolerance_m);
        if (!q) continue;
        const double change = largest_joint_change(*q, seed_q_rad);
        if (change < best_change) {
            best_change = change;
            best = std::move(q);
        }
        if (best_change < 0.05) break;
    }
    return best;
}

}  // namespace

// The models behind ArmKinematics, each built on first use: one for the forward kinematics,
// and an Assembler for each kind of IK goal.
struct ArmKinematics::Models {
    struct Forward {
        explicit Forward(const RobotDescription& robot) : model(robot, std::nullopt, false), state(model.realize_topology()) {}
        ArmModel model;
        SimTK::State state;
    };

    explicit Models(const RobotDescription& description) : robot(description) {}

    Forward& forward() {
        if (!forward_model) forward_model = std::make_unique<Forward>(robot);
        return *forward_model;
    }

    const ReachBall& reach() {
        if (!reach_ball) {
            Forward& f = forward();
            const std::vector<double> zero(robot.joint_count(), 0.0);
            // Points fixed in consecutive bodies: each pin's origin (where its F and M frames
            // meet), then the end effector; joint 1's origin is fixed in the base.
            const SimTK::Vec3 end_effector = pose_at(f.model, f.state, zero).p();
            std::vector<SimTK::Vec3> points;
            for (std::size_t j = 0; j < f.model.joint_count(); ++j) {
                const SimTK::MobilizedBody::Pin& pin = f.model.joint(j);
                points.push_back(pin.getBodyTransform(f.state) * pin.getOutboardFrame(f.state).p());
            }
            points.push_back(end_effector);
            ReachBall ball;
            for (int i = 0; i < 3; ++i) ball.centre_m[std::size_t(i)] = points.front()[i];
            for (std::size_t k = 1; k < points.size(); ++k) ball.radius_m += (points[k] - points[k - 1]).norm();
            reach_ball = ball;
        }
        return *reach_ball;
    }

    // No configuration puts the end effector within tolerance_m of the target (1e-9 m of margin
    // for the rounding of the radius and of the solver's own forward-kinematics check).
    bool beyond_reach(const Pose& target, double tolerance_m) {
        const ReachBall& ball = reach();
        const double distance_m = std::hypot(target.position_m[0] - ball.centre_m[0],
                                             target.position_m[1] - ball.centre_m[1],
                                             target.position_m[2] - ball.centre_m[2]);
        return distance_m > ball.radius_m + tolerance_m + 1e-9;
    }

    IkSolver& solver(bool match_orientation) {
        std::unique_ptr<IkSolver>& solver = match_orientation ? with_orientation : position_only;
        if (!solver) solver = std::make_unique<IkSolver>(robot, match_orientation);
        return *solver;
    }

    const RobotDescription robot;  // first: the models refer to it
    std::unique_ptr<Forward> forward_model;
    std::unique_ptr<IkSolver> with_orientation, position_only;
    std::optional<ReachBall> reach_ball;
};

ArmKinematics::ArmKinematics(const RobotDescription& robot) : models_(std::make_unique<Models>(robot)) {}
ArmKinematics::~ArmKinematics() = default;

const RobotDescription& ArmKinematics::robot() const { return models_->robot; }

const ArmKinematics::ReachBall& ArmKinematics::reach() { return models_->reach(); }

Pose ArmKinematics::forward(const std::vector<double>& q_rad) {
    check_q(models_->robot, q_rad, "forward_kinematics");
    Models::Forward& forward = models_->forward();
    return to_pose(pose_at(forward.model, forward.state, q_rad));
}

std::optional<std::vector<double>> ArmKinematics::inverse(const Pose& target, const std::vector<double>& seed_q_rad,
                                                          bool match_orientation, double tolerance_m) {
    check_q(models_->robot, seed_q_rad, "inverse_kinematics");
    if (models_->beyond_reach(target, tolerance_m)) return std::nullopt;
    IkSolver& solver = models_->solver(match_orientation);
    solver.set_target(target);
    return nearest_solution(solver, models_->robot, seed_q_rad, tolerance_m);
}

IkPathResult ArmKinematics::inverse_path(const std::vector<Pose>& targets, const std::vector<double>& seed_q_rad,
                                         double tolerance_m) {
    check_q(models_->robot, seed_q_rad, "inverse_kinematics_path");
    IkSolver& solver = models_->solver(true);
    IkPathResult result;
    std::vector<double> previous = seed_q_rad;
    for (std::size_t k = 0; k < targets.size(); ++k) {
        if (models_->beyond_reach(targets[k], tolerance_m)) {
            result.failed_knot = k;
            return result;
        }
        solver.set_target(targets[k]);
        // Knots are close together: the previous knot's solution is the natural start, and
        // the restarts are only a fallback.
        std::optional<std::vector<double>> q = solver.solve_from(previous, previous, tolerance_m);
        if (!q) q = nearest_solution(solver, models_->robot, previous, tolerance_m);
        if (!q) {
            result.failed_knot = k;
            return result;
        }
        result.q_rad.push_back(*q);
        previous = *q;
    }
    return result;
}

std::optional<std::vector<double>> inverse_kinematics(const RobotDescription& robot, const Pose& target,
                                                      const std::vector<double>& seed_q_rad,
                                                      bool match_orientation, double tolerance_m) {
    return ArmKinematics(robot).inverse(target, seed_q_rad, match_orientation, tolerance_m);
}

IkPathResult inverse_kinematics_path(const RobotDescription& robot, const std::vector<Pose>& targets,
                                     const std::vector<double>& seed_q_rad, double tolerance_m) {
    return ArmKinematics(robot).inverse_path(targets, seed_q_rad, tolerance_m);
}

}  // namespace estbench

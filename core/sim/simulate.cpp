// simulate(): integrates the arm tracking a reference and records the truth at exact report times.
//
// The payload is handled by switching between two prebuilt plants (arm, and arm with the payload
// merged into the hand body) at the event times: the "topology swap" of debian-deps.md without
// rebuilding anything at run time. t, q and u carry over; u-dot jumps, as it physically does.
//
// Reports: the integrator returns after every internal step (Simbody's own interpolation copies
// the whole State for every report, ~30 us); reports inside the step use the same cubic Hermite
// interpolation of q and u that Simbody uses, and u-dot is realized from that interpolated state
// on a scratch State that is never copied.
#include "sim/simulation.hpp"

#include "sim/arm_forces.hpp"
#include "sim/arm_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace estbench {
namespace {

using sim_detail::ArmModel;
using sim_detail::ComputedTorqueController;
using sim_detail::ControllerSettings;
using sim_detail::JointFriction;

struct Plant {
    std::unique_ptr<ArmModel> model;
    const ComputedTorqueController* controller = nullptr;  // owned by the force subsystem
    SimTK::State scratch;                                  // for interpolated reports
    std::unique_ptr<SimTK::Integrator> integrator;
};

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
        SimTK::Force::Custom(plant->model->forces(), controller);
        plant->controller = controller;
    }
    plant->scratch = plant->model->realize_topology();
    switch (options.integrator) {
        case IntegratorKind::cpodes_bdf:
            plant->integrator = std::make_unique<SimTK::CPodesIntegrator>(plant->model->system(), SimTK::CPodes::BDF,
                                                                          SimTK::CPodes::Newton);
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

[[noreturn]] void fail(const std::string& what) { throw SimulationError(what); }

void check_options(const RobotDescription& robot, const ReferenceTrajectory& reference,
                   const SimulationOptions& options, double duration_s) {
    const std::size_t n = robot.joint_count();
    if (reference.joint_count() != n)
        fail("the reference trajectory has " + std::to_string(reference.joint_count()) +
             " joints but robot '" + robot.name + "' has " + std::to_string(n));
    if (!(options.report_rate_hz > 0.0) || !std::isfinite(options.report_rate_hz))
        fail("report_rate_hz must be a finite number > 0");
    if (!(duration_s > 0.0) || !std::isfinite(duration_s))
        fail("the simulated duration must be > 0 s (duration_s, or the reference's duration)");
    if (!(options.accuracy > 0.0 && options.accuracy < 1.0)) fail("accuracy must be in (0, 1)");
    if (!(options.controller_natural_frequency_rad_s > 0.0))
        fail("controller_natural_frequency_rad_s must be > 0");
    if (!(options.friction_compensation >= 0.0 && options.friction_compensation <= 1.0))
        fail("friction_compensation must be in [0, 1]");
    if (!options.initial_q_rad.empty() && options.initial_q_rad.size() != n)
        fail("initial_q_rad has " + std::to_string(options.initial_q_rad.size()) + " values, expected " +
             std::to_string(n));
    if (!options.initial_qd_rad_s.empty() && options.initial_qd_rad_s.size() != n)
        fail("initial_qd_rad_s has " + std::to_string(options.initial_qd_rad_s.size()) +
             " values, expected " + std::to_string(n));
    if (!options.payload_events.empty() && !options.payload) fail("payload events given without a payload");
    bool attached = false;
    double previous_s = 0.0;
    for (const PayloadEvent& event : options.payload_events) {
        std::ostringstream where;
        where << "payload event at t = " << event.time_s << " s: ";
        if (!(event.time_s >= previous_s) || event.time_s > duration_s)
            fail(where.str() + "events must be sorted by time and lie within [0, duration]");
        if (event.attach == attached)
            fail(where.str() + (attached ? "attach while the payload is already held"
                                         : "release while no payload is held"));
        attached = event.attach;
        previous_s = event.time_s;
    }
}

// Where the truth goes: one row per report time, written in place.
class TruthWriter {
public:
    TruthWriter(SimulationResult& result, const ReferenceTrajectory& reference, std::size_t joints,
                std::size_t reports, bool energy)
        : result_(result), reference_(reference), n_(joints), q_ref_(joints), qd_ref_(joints), qdd_ref_(joints) {
        result.truth.position_rad.joint_count = n_;
        result.truth.velocity_rad_s.joint_count = n_;
        result.truth.acceleration_rad_s2.joint_count = n_;
        result.applied_torque_nm.joint_count = n_;
        result.reference_q_rad.joint_count = n_;
        result.truth.time_s.resize(reports);
        for (JointMatrix* m : {&result.truth.position_rad, &result.truth.velocity_rad_s,
                               &result.truth.acceleration_rad_s2, &result.applied_torque_nm,
                               &result.reference_q_rad})
            m->data.assign(reports * n_, 0.0);
        if (energy) result.mechanical_energy_j.assign(reports, 0.0);
    }

    // Records report k from `state`, realized through Stage::Acceleration.
    void write(std::size_t k, const Plant& plant, const SimTK::State& state) {
        const std::size_t row = k * n_;
        result_.truth.time_s[k] = state.getTime();
        const SimTK::Vector& q = state.getQ();
        const SimTK::Vector& u = state.getU();
        const SimTK::Vector& udot = state.getUDot();
        double* q_out = &result_.truth.position_rad.data[row];
        double* u_out = &result_.truth.velocity_rad_s.data[row];
        double* a_out = &result_.truth.acceleration_rad_s2.data[row];
        for (std::size_t j = 0; j < n_; ++j) {
            q_out[j] = q[int(j)];
            u_out[j] = u[int(j)];
            a_out[j] = udot[int(j)];
        }
        if (plant.controller) {
            const SimTK::Vector& tau = plant.controller->applied_torque(state);
            for (std::size_t j = 0; j < n_; ++j) result_.applied_torque_nm.data[row + j] = tau[int(j)];
        }
        reference_.evaluate(state.getTime(), q_ref_.data(), qd_ref_.data(), qdd_ref_.data());
        for (std::size_t j = 0; j < n_; ++j) {
            result_.reference_q_rad.data[row + j] = q_ref_[j];
            result_.max_tracking_error_rad = std::max(result_.max_tracking_error_rad, std::abs(q_out[j] - q_ref_[j]));
        }
        if (!result_.mechanical_energy_j.empty())
            result_.mechanical_energy_j[k] = plant.model->system().calcEnergy(state);
    }

private:
    SimulationResult& result_;
    const ReferenceTrajectory& reference_;
    std::size_t n_;
    std::vector<double> q_ref_, qd_ref_, qdd_ref_;
};

// The continuous part of one step end: y = (q, u) and its time derivative.
struct StepEnd {
    double t_s = 0.0;
    std::vector<double> q, qdot, u, udot;

    void capture(const SimTK::State& state) {
        t_s = state.getTime();
        const auto copy = [](const SimTK::Vector& from, std::vector<double>& to) {
            to.resize(std::size_t(from.size()));
            for (int i = 0; i < from.size(); ++i) to[std::size_t(i)] = from[i];
        };
        copy(state.getQ(), q);
        copy(state.getQDot(), qdot);
        copy(state.getU(), u);
        copy(state.getUDot(), udot);
    }
};

// Simbody's interpolateOrder3 (IntegratorRep.h): cubic Hermite on [t0, t1].
void hermite(const StepEnd& a, const StepEnd& b, double t_s, SimTK::State& out) {
    const double h = b.t_s - a.t_s, d = (t_s - a.t_s) / h;
    const double cy1 = d * d * (3 - 2 * d), cy0 = 1 - cy1;
    const double hdd1 = h * d * (d - 1), cf1 = hdd1 * d, cf0 = cf1 - hdd1;
    out.setTime(t_s);
    SimTK::Vector& q = out.updQ();
    for (int i = 0; i < q.size(); ++i) {
        const auto k = std::size_t(i);
        q[i] = cy0 * a.q[k] + cy1 * b.q[k] + cf0 * a.qdot[k] + cf1 * b.qdot[k];
    }
    SimTK::Vector& u = out.updU();
    for (int i = 0; i < u.size(); ++i) {
        const auto k = std::size_t(i);
        u[i] = cy0 * a.u[k] + cy1 * b.u[k] + cf0 * a.udot[k] + cf1 * b.udot[k];
    }
}

}  // namespace

SimulationResult simulate(const RobotDescription& robot, const ReferenceTrajectory& reference,
                          const SimulationOptions& options) {
    const auto wall_start = std::chrono::steady_clock::now();
    const double duration_s = options.duration_s > 0.0 ? options.duration_s : reference.duration_s();
    check_options(robot, reference, options, duration_s);
    const std::size_t n = robot.joint_count();
    const double rate_hz = options.report_rate_hz;
    const auto report_count = std::size_t(std::floor(duration_s * rate_hz * (1.0 + 1e-12))) + 1;
    const auto report_time = [rate_hz](std::size_t k) { return double(k) / rate_hz; };

    // Plants: [0] the bare arm, [1] the arm holding the payload. The controller's model is the
    // bare arm, so with the payload it uses a separate copy of that model.
    std::unique_ptr<ArmModel> controller_model;
    std::unique_ptr<Plant> plants[2];
    try {
        plants[0] = build_plant(robot, std::nullopt, options, reference, nullptr);
        if (options.payload) {
            controller_model = std::make_unique<ArmModel>(robot, std::nullopt, options.gravity);
            controller_model->realize_topology();
            plants[1] = build_plant(robot, options.payload, options, reference, controller_model.get());
        }
    } catch (const SimTK::Exception::Base& error) {
        fail(std::string("cannot build the Simbody model of '") + robot.name + "': " + error.what());
    }

    SimulationResult result;
    result.truth.joint_names.clear();
    for (const JointDescription& joint : robot.joints) result.truth.joint_names.push_back(joint.name);
    TruthWriter writer(result, reference, n, report_count, options.record_energy);

    // Initial state.
    std::vector<double> q(n), u(n, 0.0), qd_ref(n), qdd_ref(n);
    reference.evaluate(0.0, q.data(), qd_ref.data(), qdd_ref.data());
    if (options.control) u = qd_ref;
    if (!options.initial_q_rad.empty()) q = options.initial_q_rad;
    if (!options.initial_qd_rad_s.empty()) u = options.initial_qd_rad_s;

    // Segments between payload events; at each boundary the other plant takes over.
    std::vector<double> boundaries{0.0};
    for (const PayloadEvent& event : options.payload_events) boundaries.push_back(event.time_s);
    boundaries.push_back(duration_s);

    std::size_t next_report = 0;
    double t_s = 0.0;
    bool attached = false;
    std::size_t next_event = 0;
    StepEnd previous, current;
    try {
        for (std::size_t segment = 0; segment + 1 < boundaries.size(); ++segment) {
            // Events at this boundary (several at one time are applied in order).
            while (next_event < options.payload_events.size() &&
                   options.payload_events[next_event].time_s <= t_s) {
                attached = options.payload_events[next_event].attach;
                ++next_event;
            }
            const double t_end_s = boundaries[segment + 1];
            if (t_end_s <= t_s && segment + 2 < boundaries.size()) continue;

            Plant& plant = *plants[attached ? 1 : 0];
            SimTK::Integrator& integrator = *plant.integrator;
            SimTK::State start = plant.model->system().getDefaultState();
            plant.model->set_state(start, t_s, q.data(), u.data());
            integrator.initialize(start);
            const SimTK::State& advanced = integrator.getState();
            plant.model->system().realize(advanced, SimTK::Stage::Acceleration);
            previous.capture(advanced);
            while (next_report < report_count && report_time(next_report) <= t_s) {
                writer.write(next_report, plant, advanced);
                ++next_report;
            }

            while (integrator.getTime() < t_end_s) {
                double t_stop_s = t_end_s;
                if (options.report_at_step_ends && next_report < report_count)
                    t_stop_s = std::min(t_stop_s, report_time(next_report));
                integrator.stepTo(t_stop_s, t_stop_s);
                const SimTK::State& state = integrator.getState();
                if (state.getTime() <= previous.t_s) continue;  // start-of-interval return
                // The integrator may have left the step end at Stage::Velocity; this realize is
                // the evaluation its next step starts from, so it costs nothing extra.
                plant.model->system().realize(state, SimTK::Stage::Acceleration);
                current.capture(state);
                while (next_report < report_count && report_time(next_report) <= current.t_s) {
                    const double t_k = report_time(next_report);
                    if (t_k == current.t_s) {
                        writer.write(next_report, plant, state);
                    } else {
                        hermite(previous, current, t_k, plant.scratch);
                        plant.model->system().realize(plant.scratch, SimTK::Stage::Acceleration);
                        writer.write(next_report, plant, plant.scratch);
                    }
                    ++next_report;
                }
                std::swap(previous, current);
            }
            result.integrator_steps += integrator.getNumStepsTaken();
            t_s = integrator.getTime();
            const SimTK::State& last = integrator.getState();
            for (std::size_t j = 0; j < n; ++j) {
                q[j] = plant.model->joint(j).getAngle(last);
                u[j] = plant.model->joint(j).getRate(last);
            }
        }
    } catch (const SimulationError&) {
        throw;
    } catch (const std::exception& error) {
        std::ostringstream what;
        what << "simulation failed near t = " << t_s << " s: " << error.what();
        fail(what.str());
    }
    result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
}

}  // namespace estbench

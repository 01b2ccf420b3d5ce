// simulate(): integrates the arm tracking a reference and records the truth at exact report times.
//
// The payload is handled by switching between two prebuilt plants (arm, and arm with the payload
// merged into the hand body) at the event times: the "topology swap" of debian-deps.md without
// rebuilding anything at run time. t, q and u carry over; u-dot jumps, as it physically does.
// A report exactly at an event time shows the state just before the event (except at t = 0).
//
// Reports: the integrator returns after every internal step (Simbody's own interpolation copies
// the whole State for every report, ~30 us); DenseReporter turns step ends into report rows.
#include "sim/simulation.hpp"

#include "sim/dense_reports.hpp"
#include "sim/plant.hpp"
#include "sim/truth_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace estbench {
namespace {

using sim_detail::ArmModel;
using sim_detail::DenseReporter;
using sim_detail::Plant;
using sim_detail::TruthRecorder;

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

}  // namespace

SimulationResult simulate(const RobotDescription& robot, const ReferenceTrajectory& reference,
                          const SimulationOptions& options) {
    const auto wall_start = std::chrono::steady_clock::now();
    const double requested_s = options.duration_s > 0.0 ? options.duration_s : reference.duration_s();
    check_options(robot, reference, options, requested_s);
    const std::size_t n = robot.joint_count();
    const double rate_hz = options.report_rate_hz;
    // Reports k / rate for k = 0 .. last; a duration that is a whole number of report periods
    // up to rounding (a sum of segment durations, say) keeps its last report, and the
    // integration runs to that report's time.
    const auto last_report = std::size_t(std::floor(requested_s * rate_hz + 1e-6));
    const std::size_t report_count = last_report + 1;
    const double duration_s = std::max(requested_s, double(last_report) / rate_hz);

    // Plants: [0] the bare arm, [1] the arm holding the payload. The controller's model is the
    // bare arm, so with the payload it uses a separate copy of that model.
    std::unique_ptr<ArmModel> controller_model;
    std::unique_ptr<Plant> plants[2];
    try {
        plants[0] = sim_detail::build_plant(robot, std::nullopt, options, reference, nullptr);
        if (options.payload) {
            controller_model = std::make_unique<ArmModel>(robot, std::nullopt, options.gravity);
            controller_model->realize_topology();
            plants[1] = sim_detail::build_plant(robot, options.payload, options, reference, controller_model.get());
        }
    } catch (const SimTK::Exception::Base& error) {
        fail(std::string("cannot build the Simbody model of '") + robot.name + "': " + error.what());
    }

    SimulationResult result;
    for (const JointDescription& joint : robot.joints) result.truth.joint_names.push_back(joint.name);
    TruthRecorder recorder(result, reference, n, report_count, options.record_energy);
    DenseReporter reporter(recorder, rate_hz, report_count, options.acceleration_reports);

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

    double t_s = 0.0;
    bool attached = false;
    std::size_t next_event = 0;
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
            const SimTK::MultibodySystem& system = plant.model->system();
            SimTK::Integrator& integrator = *plant.integrator;
            SimTK::State start = system.getDefaultState();
            plant.model->set_state(start, t_s, q.data(), u.data());
            integrator.initialize(start);
            system.realize(integrator.getState(), SimTK::Stage::Acceleration);
            reporter.begin_segment(plant, integrator.getState());

            while (integrator.getTime() < t_end_s) {
                double t_stop_s = t_end_s;
                if (options.report_at_step_ends && !reporter.done())
                    t_stop_s = std::min(t_stop_s, reporter.next_report_time_s());
                const double t_before_s = integrator.getTime();
                integrator.stepTo(t_stop_s, t_stop_s);
                const SimTK::State& state = integrator.getState();
                if (state.getTime() <= t_before_s) continue;  // start-of-interval return
                // The integrator may leave a step end at Stage::Velocity; its next step starts
                // from this realize, so it costs nothing extra.
                system.realize(state, SimTK::Stage::Acceleration);
                reporter.step_end(state);
            }
            reporter.end_segment();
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

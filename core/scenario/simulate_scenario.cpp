// The pipeline from a loaded scenario to its ground truth, with the simulation-time realism
// guard: a truth the real arm could not produce never reaches an estimator.
#include "scenario/realism_guards.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_realism.hpp"

namespace estbench {

SimulationResult simulate_scenario(const Scenario& scenario, double report_rate_hz) {
    if (!scenario.reference) throw SimulationError("scenario " + scenario.name + " has no reference trajectory");
    SimulationOptions options;
    options.report_rate_hz = report_rate_hz;
    options.duration_s = scenario.duration_s;
    options.accuracy = scenario.simulation.accuracy;
    options.friction = scenario.simulation.friction;
    options.gravity = scenario.simulation.gravity;
    options.control = true;
    options.payload = scenario.payload;
    options.payload_events = scenario.payload_events;
    SimulationResult result = simulate(scenario.robot, *scenario.reference, options);
    if (const auto violation =
            simulated_realism_violation(scenario, summarize_realism(scenario, result, report_rate_hz)))
        throw RealismError(*violation);
    return result;
}

}  // namespace estbench

// The pipeline from a loaded scenario to its ground truth.
#include "scenario/scenario.hpp"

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
    return simulate(scenario.robot, *scenario.reference, options);
}

}  // namespace estbench

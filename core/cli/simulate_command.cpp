// `estbench simulate SCENARIO.yaml --rate HZ -o truth.csv`: simulates a scenario and writes its
// ground truth (t,q1..qN,qd1..qdN,qdd1..qddN). With --summary, prints how hard each scenario
// drives the arm against the robot's limits (peak speeds and torques), as a Markdown table;
// several scenarios may then be given. With --plan, prints each scenario's segments (joint
// targets chosen by inverse kinematics, timings, peak speeds) without simulating.
#include "cli/commands.hpp"
#include "report/realism_table.hpp"
#include "report/scenario_plan_text.hpp"
#include "report/truth_csv.hpp"
#include "scenario/scenario.hpp"
#include "scenario/path_tracking_error.hpp"
#include "scenario/scenario_realism.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <exception>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench::cli {

namespace {

struct SimulateOptions {
    std::vector<std::filesystem::path> scenarios;
    double rate_hz = 10000.0;
    std::filesystem::path output;
    bool summary = false;
    bool plan = false;
};

int run_simulate(const SimulateOptions& o) {
    if (!(std::isfinite(o.rate_hz) && o.rate_hz > 0.0))
        throw std::runtime_error("--rate must be a finite number of Hz > 0");
    if (!o.output.empty() && o.scenarios.size() != 1)
        throw std::runtime_error("-o takes one scenario; give several only with --summary");

    std::vector<ScenarioRealism> realism;
    int failures = 0;
    for (const auto& file : o.scenarios) {
        try {
            const Scenario scenario = load_scenario(file);
            if (o.plan) {
                std::cout << scenario_plan_markdown(scenario) << "\n";
                if (o.output.empty() && !o.summary) continue;
            }
            for (const ScenarioMilestone& m : scenario.milestones)
                spdlog::debug("{}: {} at t = {:.3f} s", scenario.name, m.name, m.time_s);
            const SimulationResult result = simulate_scenario(scenario, o.rate_hz);
            spdlog::info("simulated {}: {:.3f} s at {} Hz in {:.2f} s ({:.1f}x real time), {} reports, "
                         "max tracking error {:.3g} rad",
                         scenario.name, scenario.duration_s, o.rate_hz, result.wall_time_s,
                         result.wall_time_s > 0 ? scenario.duration_s / result.wall_time_s : 0.0,
                         result.truth.sample_count(), result.max_tracking_error_rad);
            for (const PathTrackingError& e : path_tracking_errors(scenario, result.truth))
                spdlog::info("{}: {} '{}': the simulated hand is at most {:.3f} mm from the commanded point "
                             "(reference joints: {:.4f} mm), slowest cruise speed {:.4f} m/s",
                             scenario.name, e.kind, e.segment, 1000.0 * e.max_truth_error_m,
                             1000.0 * e.max_reference_error_m, e.min_hand_speed_m_s);
            if (!o.output.empty()) {
                write_truth_csv(o.output, result.truth);
                spdlog::info("wrote {}", o.output.string());
            }
            if (o.summary) realism.push_back(summarize_realism(scenario, result, o.rate_hz));
        } catch (const std::exception& e) {
            // One bad scenario does not cost the others' results.
            spdlog::error("{}", e.what());
            ++failures;
        }
    }
    if (o.summary && !realism.empty()) std::cout << realism_markdown_table(realism);
    return failures == 0 ? 0 : 1;
}

}  // namespace

void register_simulate_command(CLI::App& app, CommandAction& action) {
    auto options = std::make_shared<SimulateOptions>();
    CLI::App* command = app.add_subcommand(
        "simulate", "Simulate a scenario and write its ground truth (t, q, qd, qdd per joint); "
                    "without -o, --summary or --plan, simulate each scenario and report its speed "
                    "(x real time) and tracking error, writing nothing");
    command->add_option("scenario", options->scenarios, "Scenario file(s) (YAML)")->required();
    command->add_option("--rate", options->rate_hz,
                        "Truth report rate (Hz); rows at t = k / rate exactly")
        ->default_val(10000.0);
    command->add_option("-o,--output", options->output,
                        "Truth CSV to write: t,q1..qN,qd1..qdN,qdd1..qddN (s, rad, rad/s, rad/s^2)");
    command->add_flag("--summary", options->summary,
                      "Print peak joint speeds, accelerations and torques against the robot's "
                      "limits (Markdown table)");
    command->add_flag("--plan", options->plan,
                      "Print each segment's joint targets, timing and peak joint speeds (Markdown), "
                      "without simulating unless -o or --summary is given too");
    command->callback([&action, options] { action = [options] { return run_simulate(*options); }; });
}

}  // namespace estbench::cli

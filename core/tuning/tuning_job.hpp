// One tuning job: one estimator at one (rate, sensor), all scenarios. Its worker process
// measures the training logs once, runs the searches in-process (shared global phase, then
// each objective's local refinement), scores every chosen configuration on the held-out seeds
// (each a full matrix run: execute_run, result file under <tuning dir>/runs/) and reports every
// step through its pipe (tuning_records.hpp). Given the measurements of an earlier attempt
// that died, it replays them: same inputs, same history, same choice.
#pragma once

#include "matrix/matrix_file.hpp"
#include "plugin_host/plugin_library.hpp"
#include "results/planned_run.hpp"
#include "scenario/scenario.hpp"
#include "series/kinematic_series.hpp"
#include "tuning/search_space.hpp"
#include "tuning/tuning_records.hpp"
#include "tuning/tuning_spec.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace estbench {

// What an objective trains on and what its choice is scored on.
struct TuningObjective {
    std::string name;      // "all", "self:<scenario>", "loso:<scenario>", "lo_sensor:<sensor>", "lo_rate:<rate>"
    std::string protocol;  // "tuned_all", "tuned_self", "loso", "lo_sensor", "lo_rate"
    std::vector<std::size_t> training_scenarios;
    std::vector<std::size_t> scored_scenarios;
};

// The protocol of a transfer objective's name ("lo_sensor:x" -> "lo_sensor"), and its source
// (the other sensor's name, or the other rate as number_text prints it).
inline constexpr const char* kLeaveOneSensorOut = "lo_sensor";
inline constexpr const char* kLeaveOneRateOut = "lo_rate";
std::string transfer_protocol(const std::string& objective_name);
std::string transfer_source(const std::string& objective_name);

// "all" (every scenario; scored on each), then per scenario "self:<s>" (trained and scored on
// s), then, with two or more scenarios and leave_one_scenario_out, per scenario "loso:<s>"
// (trained on the others, scored on s).
std::vector<TuningObjective> tuning_objectives(const std::vector<Scenario>& scenarios,
                                               bool leave_one_scenario_out);

struct TuningJob {
    std::size_t rate = 0;    // index into matrix.rates_hz
    std::size_t sensor = 0;  // index into matrix.sensors
    std::size_t plugin = 0;  // index into spec.plugins
    // A transfer job searches nothing: it scores the tuned_all choices of other cells (another
    // sensor at this rate, a neighbouring rate with this sensor), named lo_sensor:<sensor> and
    // lo_rate:<rate>, on this cell's held-out seeds of every scenario.
    std::vector<ChosenConfiguration> transferred;
};

// The objectives a job's choices answer: tuning_objectives() for a search job, one per
// transferred configuration (trained on every scenario of its source, scored on each) for a
// transfer job.
std::vector<TuningObjective> job_objectives(const std::vector<Scenario>& scenarios, const TuningSpec& spec,
                                            const TuningJob& job);

// Read-only inputs shared by every job (built once by the parent before it forks).
struct TuningContext {
    const Matrix& matrix;
    const TuningSpec& spec;
    const std::vector<Scenario>& scenarios;
    const std::vector<KinematicSeries>& truths;  // per scenario
    const std::vector<std::shared_ptr<const PluginLibrary>>& libraries;  // per spec plugin
    const std::vector<SearchSpace>& spaces;      // per spec plugin (found plugins)
    std::filesystem::path tuning_dir;            // <run folder>/tuning
};

// The held-out runs of a job's chosen configurations, deduplicated by run id, in a fixed order
// (objective order, then scored scenario, then held-out seed).
struct HeldOutRun {
    PlannedRun run;
    std::vector<double> parameter_values;
    std::vector<std::string> objectives;  // every objective whose choice this run scores
};
std::vector<HeldOutRun> held_out_runs(const TuningContext& context, const TuningJob& job,
                                      const std::vector<ChosenConfiguration>& chosen);

// An objective's value from its training scenarios' values: their geometric or arithmetic mean
// (TuningSpec::scenario_mean); kFailedObjective for none, or (geometric) when one failed.
double combine_scenarios(const std::vector<double>& values, bool any_failed, ScenarioMean mean);

// The worker's body; returns its exit status (0 after the END line).
int run_tuning_job(const TuningContext& context, const TuningJob& job,
                   const std::vector<Measurement>& replay, int report_fd);

}  // namespace estbench

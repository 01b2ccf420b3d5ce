#include "runner/matrix_plan.hpp"

#include "matrix/run_identity.hpp"
#include "matrix/yaml_fields.hpp"
#include "plugin_host/parameter_values.hpp"
#include "report/number_text.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace estbench {

namespace {

std::vector<Scenario> load_scenarios(const Matrix& matrix) {
    std::vector<Scenario> scenarios;
    std::set<std::string> names;
    for (std::size_t i = 0; i < matrix.scenario_files.size(); ++i) {
        try {
            scenarios.push_back(load_scenario(matrix.scenario_files[i]));
        } catch (const std::exception& e) {
            throw MatrixError(matrix.scenario_where[i] + ": cannot load the scenario: " + e.what());
        }
        if (!names.insert(scenarios.back().name).second)
            throw MatrixError(matrix.scenario_where[i] + ": another scenario of the matrix is "
                              "also named '" + scenarios.back().name + "'");
    }
    return scenarios;
}

ResolvedConfiguration resolve(const EstimatorConfiguration& configuration,
                              const PluginCatalog& catalog,
                              const std::vector<std::filesystem::path>& folders) {
    ResolvedConfiguration resolved;
    resolved.plugin_id = configuration.plugin_id;
    resolved.library = catalog.find(configuration.plugin_id);
    if (!resolved.library) {
        std::string searched;
        for (const auto& f : folders) searched += (searched.empty() ? "" : ", ") + f.string();
        std::string message = configuration.where + ": " + catalog.why_missing(configuration.plugin_id) +
                              "; searched: " + searched;
        if (!catalog.refused().empty())
            message += "; " + std::to_string(catalog.refused().size()) +
                       " plugin files were refused: `estbench plugins` says why";
        throw MatrixError(message);
    }
    const PluginInfo& info = resolved.library->info();
    std::map<std::string, double> settings(configuration.settings.begin(), configuration.settings.end());
    try {
        resolved.parameter_values = resolve_parameters(info, settings);
    } catch (const ParameterError& e) {
        throw MatrixError(configuration.where + ": " + e.what());
    }
    resolved.plugin_version = info.version;
    resolved.plugin_sha256 = info.sha256;
    resolved.params = format_parameters(info, resolved.parameter_values);
    resolved.causal = info.is_causal;
    return resolved;
}

std::string value_text(const std::string& value) { return "'" + value + "'"; }
std::string value_text(double value) { return number_text(value); }
std::string value_text(std::uint64_t value) { return std::to_string(value); }

template <class T>
void check_filter(const std::optional<std::vector<T>>& filter, const std::vector<T>& known,
                  const std::string& where, const std::string& what) {
    if (!filter) return;
    for (const T& value : *filter)
        if (std::find(known.begin(), known.end(), value) == known.end())
            throw MatrixError(where + ": names a " + what + " that is not in the matrix: " +
                              value_text(value));
}

void check_keep(const Matrix& matrix, const std::vector<Scenario>& scenarios) {
    std::vector<std::string> scenario_names, sensor_names;
    for (const auto& s : scenarios) scenario_names.push_back(s.name);
    for (const auto& s : matrix.sensors) sensor_names.push_back(s.name);
    check_filter(matrix.keep.scenarios, scenario_names, matrix.keep.where, "scenario");
    check_filter(matrix.keep.sensors, sensor_names, matrix.keep.where, "sensor");
    check_filter(matrix.keep.rates_hz, matrix.rates_hz, matrix.keep.where, "rate");
    check_filter(matrix.keep.seeds, matrix.seeds, matrix.keep.where, "seed");
}

// Sensor settings that depend on the robot (a step per joint) or the rate (jitter below half
// a period) are checked once per scenario and rate, before anything runs.
void check_sensors(const Matrix& matrix, const std::vector<Scenario>& scenarios) {
    for (const Scenario& scenario : scenarios)
        for (double rate : matrix.rates_hz)
            for (const SensorModel& sensor : matrix.sensors) {
                if (!sensor.applies_at(rate)) continue;  // no cells: a note, not a check
                try {
                    validate_sensor_model(sensor, scenario.robot.joint_count(), rate);
                } catch (const SensorModelError& e) {
                    // e.what() is "file:line: sensors.name.key: what"; say which combination.
                    throw MatrixError(std::string(e.what()) + " (scenario '" + scenario.name + "', " +
                                      std::to_string(scenario.robot.joint_count()) + " joints, " +
                                      number_text(rate) + " Hz)");
                }
            }
}

}  // namespace

MatrixPlan make_plan(const Matrix& matrix, const PluginCatalog& catalog,
                     const std::vector<std::filesystem::path>& searched_folders) {
    MatrixPlan plan;
    plan.matrix = matrix;
    plan.scenarios = load_scenarios(matrix);
    check_keep(matrix, plan.scenarios);
    check_sensors(matrix, plan.scenarios);

    std::map<std::string, std::string> seen;  // plugin + params -> where
    for (const EstimatorConfiguration& configuration : expand_estimators(matrix)) {
        ResolvedConfiguration resolved = resolve(configuration, catalog, searched_folders);
        const std::string key = resolved.plugin_id + " " + resolved.params;
        if (auto [it, inserted] = seen.emplace(key, configuration.where); !inserted)
            throw MatrixError(configuration.where + ": configuration " + resolved.plugin_id + " (" +
                              resolved.params + ") is also given by " + it->second);
        plan.configurations.push_back(std::move(resolved));
    }

    std::vector<std::string> sensor_texts;
    for (const SensorModel& sensor : matrix.sensors) sensor_texts.push_back(sensor_identity_text(sensor));
    plan.cells = expand_cells(matrix);
    plan.notes = skipped_combinations(matrix);
    const std::string limits_text = limits_identity_text(matrix);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const CellKey& cell = plan.cells[c];
        const Scenario& scenario = plan.scenarios[cell.scenario];
        const double rate = matrix.rates_hz[cell.rate];
        const SensorModel& sensor = matrix.sensors[cell.sensor];
        const std::uint64_t seed = matrix.seeds[cell.seed];
        const bool keep = keeps_estimates(matrix.keep, scenario.name, rate, sensor.name, seed);
        for (const ResolvedConfiguration& configuration : plan.configurations) {
            PlannedRun run;
            run.index = plan.runs.size();
            run.cell = c;
            run.estimator = configuration.plugin_id;
            run.plugin_version = configuration.plugin_version;
            run.params = configuration.params;
            run.causal = configuration.causal;
            run.scenario = scenario.name;
            run.rate_hz = rate;
            run.sensor = sensor.name;
            run.seed = seed;
            run.joint_count = scenario.robot.joint_count();
            run.keep_estimates = keep;
            RunIdentity identity{run.estimator, run.plugin_version, configuration.plugin_sha256,
                                 run.params, scenario.name,
                                 scenario.content_hash, matrix.truth_rate_hz, rate,
                                 sensor_texts[cell.sensor], seed, matrix.scoring,
                                 limits_text, keep_identity_text(matrix.keep, keep)};
            run.run_id = run_id(identity);
            plan.runs.push_back(std::move(run));
        }
    }
    return plan;
}

}  // namespace estbench

// A matrix resolved against the plugins found and the scenario files: every run in order with
// its id, ready to execute. Anything wrong in the matrix is found here, before any run starts.
#pragma once

#include "matrix/expansion.hpp"
#include "matrix/matrix_file.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "results/planned_run.hpp"
#include "scenario/scenario.hpp"

#include <memory>
#include <string>
#include <vector>

namespace estbench {

// One estimator configuration, with the plugin that runs it.
struct ResolvedConfiguration {
    std::shared_ptr<const PluginLibrary> library;  // null when the plugin was not found
    std::string plugin_id;
    std::string plugin_version;          // "" when not found
    std::string plugin_sha256;           // of the library file
    std::vector<double> parameter_values;  // the plugin's declared order, defaults filled in
    std::string params;                  // canonical text (format_parameters)
    bool causal = true;
    std::string load_error;              // why the plugin is missing (status failed_to_load)
};

struct MatrixPlan {
    Matrix matrix;
    std::vector<Scenario> scenarios;  // matrix.scenario_files, loaded
    std::vector<ResolvedConfiguration> configurations;
    std::vector<CellKey> cells;
    // cell-major: runs[c * configurations.size() + e] is configuration e in cell c.
    std::vector<PlannedRun> runs;
    // Sensor x rate combinations left out because the sensor declares other rates.
    std::vector<std::string> notes;

    const CellKey& cell_of(const PlannedRun& run) const { return cells[run.cell]; }
    const ResolvedConfiguration& configuration_of(const PlannedRun& run) const {
        return configurations[run.index % configurations.size()];
    }
};

// Loads the scenarios, resolves every configuration's parameters (unknown names and values
// out of range are errors naming the matrix entry), checks names and keep filters, and lists
// the runs with their ids. A plugin id that no loaded library gives is an error here, before
// any run, naming the ids found (or the libraries in conflict). Throws MatrixError.
MatrixPlan make_plan(const Matrix& matrix, const PluginCatalog& catalog,
                     const std::vector<std::filesystem::path>& searched_folders);

}  // namespace estbench

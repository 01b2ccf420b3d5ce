// The create arguments of a tuning evaluation, as the runner gives them for a matrix run
// (core/runner/run_execution.cpp): joint count, nominal period, what the sensor declares.
#pragma once

#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/plugin_library.hpp"
#include "sensor/sensor_model.hpp"
#include "series/kinematic_series.hpp"

#include <vector>

namespace estbench {

EstimatorSetup tuning_estimator_setup(const PositionLog& log, double rate_hz,
                                      const SensorModel& sensor,
                                      const std::vector<double>& parameter_values);

// The plugin's declared warm-up time (ABI 1.1 warmup_s; 0 for a 1.0 plugin).
double plugin_warmup_s(const PluginLibrary& library);

// Estimates before this time are not scored: the matrix's warm-up, or the plugin's own
// warm-up counted from the log's first sample when that is later.
double scoring_start_s(const PluginLibrary& library, double matrix_warmup_s, double first_sample_s);

}  // namespace estbench

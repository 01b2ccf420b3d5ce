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

// Estimates before this time are not scored: as a matrix run (scoring/warmup_start.hpp).
double tuning_scoring_start_s(const PluginLibrary& library, double matrix_warmup_s, double first_sample_s);

}  // namespace estbench

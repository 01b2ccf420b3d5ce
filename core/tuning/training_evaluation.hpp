// One training evaluation: a configuration run over a scenario's training logs, reduced to the
// tuning objective. The truth at every sample time is computed once per log (not per
// evaluation), and only the unshifted errors the objective needs are summed: no delay search,
// no per-update timing. The metric is the one runs.csv reports under the same name
// (tests/tuning/test_training_evaluation.cpp checks it against score_estimates).
#pragma once

#include "plugin_host/plugin_library.hpp"
#include "sensor/sensor_model.hpp"
#include "series/kinematic_series.hpp"
#include "tuning/tuning_spec.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace estbench {

// A measured log and the truth at each of its samples (row-major, samples x joints).
struct TrainingLog {
    std::uint64_t seed = 0;
    double rate_hz = 0.0;
    PositionLog log;
    std::vector<double> truth_velocity_rad_s;
    std::vector<double> truth_acceleration_rad_s2;
};

// Measures the log (the sensor model's seeded stream, as a matrix run does) and samples the
// truth at its times. Throws SensorModelError or TruthInterpolationError.
TrainingLog make_training_log(const KinematicSeries& truth, const SensorModel& sensor,
                              double rate_hz, std::uint64_t seed);

// An objective value, or why there is none.
struct ObjectiveValue {
    bool ok = true;
    double value = 0.0;  // mean over the logs x joints of the metric; kFailedObjective if !ok
    std::string note;    // why it failed (the plugin's message)
};

// What a failed evaluation scores: large, finite (so that the optimizers stay ordered).
inline constexpr double kFailedObjective = 1e30;

struct EvaluationSettings {
    TuningMetric metric = TuningMetric::vel_rmse;
    double warmup_s = 0.0;  // the matrix's scoring.warmup_s
};

// The plugin created with `parameter_values` for each log (fresh instance), run over it; the
// per-joint metric over the scored samples (after the plugin's warm-up samples and warmup_s),
// averaged over logs and joints. A plugin that throws, fails to create, or writes non-finite
// output gives ok = false with its message; this function does not throw for a plugin's fault.
ObjectiveValue evaluate_on_logs(const std::shared_ptr<const PluginLibrary>& library,
                                const std::vector<double>& parameter_values,
                                const SensorModel& sensor,
                                const std::vector<const TrainingLog*>& logs,
                                const EvaluationSettings& settings);

// The plugin's per-joint metric values for one run's estimates (helper of the above, public
// for the test against score_estimates).
std::vector<double> joint_metric(const TrainingLog& log, const KinematicSeries& estimates,
                                 std::size_t warmup_samples, double warmup_s, TuningMetric metric);

}  // namespace estbench

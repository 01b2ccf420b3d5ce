#include "tuning/training_evaluation.hpp"

#include "estimation/run_estimator.hpp"
#include "plugin_host/estimator_instance.hpp"
#include "series/truth_interpolation.hpp"
#include "tuning/estimator_setup.hpp"

#include <cmath>
#include <limits>

namespace estbench {

TrainingLog make_training_log(const KinematicSeries& truth, const SensorModel& sensor,
                              double rate_hz, std::uint64_t seed) {
    TrainingLog out;
    out.seed = seed;
    out.rate_hz = rate_hz;
    out.log = measure(truth, sensor, rate_hz, seed);
    const TruthInterpolator dense(truth);
    const std::size_t joints = truth.joint_count(), n = out.log.sample_count();
    out.truth_velocity_rad_s.resize(n * joints);
    out.truth_acceleration_rad_s2.resize(n * joints);
    std::vector<double> q(joints);
    // The truth at the true sampling instants: a sensor's stamps may differ from them.
    const std::vector<double>& instants = out.log.sample_time_s.empty() ? out.log.time_s : out.log.sample_time_s;
    for (std::size_t k = 0; k < n; ++k)
        dense.sample(instants[k], q.data(), out.truth_velocity_rad_s.data() + k * joints,
                     out.truth_acceleration_rad_s2.data() + k * joints);
    return out;
}

std::vector<double> joint_metric(const TrainingLog& log, const KinematicSeries& estimates,
                                 std::size_t warmup_samples, double warmup_s, TuningMetric metric) {
    const bool velocity = metric == TuningMetric::vel_rmse || metric == TuningMetric::vel_nrmse;
    const bool normalized = metric == TuningMetric::vel_nrmse || metric == TuningMetric::acc_nrmse;
    const std::size_t joints = log.log.joint_count(), n = estimates.sample_count();
    const JointMatrix& estimate = velocity ? estimates.velocity_rad_s : estimates.acceleration_rad_s2;
    const std::vector<double>& truth = velocity ? log.truth_velocity_rad_s : log.truth_acceleration_rad_s2;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (estimate.data.size() != n * joints) return std::vector<double>(joints, nan);
    std::size_t first = std::min(warmup_samples, n);
    while (first < n && estimates.time_s[first] < warmup_s) ++first;
    std::vector<double> squared(joints, 0.0), truth_squared(joints, 0.0);
    for (std::size_t k = first; k < n; ++k)
        for (std::size_t j = 0; j < joints; ++j) {
            const double t = truth[k * joints + j];
            const double e = estimate.data[k * joints + j] - t;
            squared[j] += e * e;
            truth_squared[j] += t * t;
        }
    std::vector<double> values(joints, nan);
    const double count = static_cast<double>(n - first);
    if (n == first) return values;
    for (std::size_t j = 0; j < joints; ++j) {
        const double rmse = std::sqrt(squared[j] / count);
        const double rms = std::sqrt(truth_squared[j] / count);
        values[j] = normalized ? (rms > 0.0 ? rmse / rms : nan) : rmse;
    }
    return values;
}

ObjectiveValue evaluate_on_logs(const std::shared_ptr<const PluginLibrary>& library,
                                const std::vector<double>& parameter_values,
                                const SensorModel& sensor,
                                const std::vector<const TrainingLog*>& logs,
                                const EvaluationSettings& settings) {
    const auto failed = [](std::string note) { return ObjectiveValue{false, kFailedObjective, std::move(note)}; };
    double sum = 0.0;
    std::size_t count = 0;
    for (const TrainingLog* log : logs) {
        const EstimatorSetup setup = tuning_estimator_setup(log->log, log->rate_hz, sensor, parameter_values);
        EstimationRun run;
        try {
            EstimatorInstance instance(library, setup);
            run = run_estimator(instance, log->log);
        } catch (const std::exception& e) {
            return failed("seed " + std::to_string(log->seed) + ": " + e.what());
        }
        if (!run.ok()) return failed("seed " + std::to_string(log->seed) + ": " + run.failure->message);
        const std::vector<double> values =
            joint_metric(*log, run.estimates, library->info().warmup_samples,
                         tuning_scoring_start_s(*library, settings.warmup_s,
                                         log->log.time_s.empty() ? 0.0 : log->log.time_s.front()), settings.metric);
        for (double v : values) {
            if (!std::isfinite(v))
                return failed("seed " + std::to_string(log->seed) + ": the metric " +
                              std::string(tuning_metric_name(settings.metric)) +
                              " is not defined for these estimates (no scored samples, or no " +
                              "accelerations)");
            sum += v;
            ++count;
        }
    }
    if (count == 0) return failed("no training log");
    return {true, sum / static_cast<double>(count), ""};
}

}  // namespace estbench

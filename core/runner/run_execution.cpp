#include "runner/run_execution.hpp"

#include "estimation/run_estimator.hpp"
#include "plugin_host/estimator_instance.hpp"
#include "report/estimates_csv.hpp"
#include "results/run_folder.hpp"
#include "runner/sensor_description.hpp"
#include "scoring/cpu_cost.hpp"
#include "scoring/scores.hpp"
#include "scoring/warmup_start.hpp"
#include "sensor/sample_instants.hpp"

#include <cmath>
#include <utility>

namespace estbench {

std::vector<RunRow> failure_rows(const PlannedRun& run, RunStatus status, const std::string& message) {
    std::vector<RunRow> rows;
    for (std::size_t j = 1; j <= std::max<std::size_t>(run.joint_count, 1); ++j) {
        RunRow row;
        row.estimator = run.estimator;
        row.params = run.params;
        row.scenario = run.scenario;
        row.rate_hz = run.rate_hz;
        row.sensor = run.sensor;
        row.seed = run.seed;
        row.joint = j;
        row.status = status;
        row.message = message;
        rows.push_back(std::move(row));
    }
    return rows;
}

std::vector<RunRow> execute_run(const RunInputs& in) {
    const PlannedRun& run = in.run;
    EstimatorSetup setup;
    setup.joint_count = in.log.joint_count();
    setup.nominal_period_s = 1.0 / run.rate_hz;
    setup.sensor = describe_sensor(in.sensor);
    setup.parameter_values = in.configuration.parameter_values;

    EstimationRun estimation;
    {
        std::unique_ptr<EstimatorInstance> instance;
        try {
            instance = std::make_unique<EstimatorInstance>(in.configuration.library, setup);
        } catch (const PluginError& e) {
            return failure_rows(run, RunStatus::error, e.what());
        }
        RunOptions options;
        options.measure_update_time = true;
        options.keep_positions = run.keep_estimates;  // only the kept estimates' file shows them
        estimation = run_estimator(*instance, in.log, options);
    }
    if (!estimation.ok()) {
        const RunFailure& failure = *estimation.failure;
        return failure_rows(run,
                            failure.kind == RunFailureKind::invalid_output ? RunStatus::invalid_output
                                                                           : RunStatus::error,
                            failure.message);
    }

    // The estimator saw the stamps; its estimates are scored at the true sampling instants.
    try {
        move_estimates_to_sample_instants(estimation.estimates, in.log);
    } catch (const std::invalid_argument& e) {
        return failure_rows(run, RunStatus::error, std::string("estimates and stamps differ: ") + e.what());
    }

    ScoringOptions scoring;
    scoring.warmup_samples = in.configuration.library->info().warmup_samples;
    scoring.warmup_s = in.log.time_s.empty()
                           ? in.scoring.warmup_s
                           : scoring_start_s(in.scoring.warmup_s, in.log.time_s.front(),
                                             in.configuration.library->info().warmup_s);
    scoring.delay_search_min_s = in.scoring.delay_search_min_s;
    scoring.delay_search_max_s = in.scoring.delay_search_max_s;
    std::vector<JointScore> scores;
    try {
        scores = in.scoring_truth != nullptr
                     ? score_estimates(*in.scoring_truth, estimation.estimates, scoring)
                     : score_estimates(in.truth, estimation.estimates, scoring);
    } catch (const std::exception& e) {
        return failure_rows(run, RunStatus::error, std::string("scoring failed: ") + e.what());
    }
    if (scores.size() != run.joint_count)
        return failure_rows(run, RunStatus::error,
                            "scoring returned " + std::to_string(scores.size()) + " joints, expected " +
                                std::to_string(run.joint_count));

    // Bounded estimates keep every error metric finite, except a NEES over a variance so small
    // that error^2 / variance overflows: that is the plugin's output too.
    for (std::size_t j = 0; j < scores.size(); ++j) {
        const JointScore& s = scores[j];
        const std::pair<const char*, double> metrics[] = {
            {"vel_rmse", s.vel_rmse},       {"acc_rmse", s.acc_rmse},   {"vel_max_abs", s.vel_max_abs},
            {"acc_max_abs", s.acc_max_abs}, {"vel_jitter", s.vel_jitter}, {"acc_jitter", s.acc_jitter},
            {"vel_nees", s.vel_nees},       {"acc_nees", s.acc_nees}};
        for (const auto& [name, value] : metrics)
            if (std::isinf(value))
                return failure_rows(run, RunStatus::invalid_output,
                                    "plugin '" + run.estimator + "': metric " + name + " of joint " +
                                        std::to_string(j + 1) + " overflows (" +
                                        (value > 0 ? "inf" : "-inf") + ") on its estimates");
    }

    const CpuCostSummary cost = summarize_cpu_cost(
        std::span<const std::int64_t>(estimation.update_time_ns), setup.joint_count);
    std::vector<RunRow> rows = failure_rows(run, RunStatus::ok, "");
    for (std::size_t j = 0; j < rows.size(); ++j) {
        rows[j].score = scores[j];
        rows[j].ns_per_sample = cost.median_ns_per_joint_sample;
        rows[j].ns_p99 = cost.p99_ns_per_joint_sample;
        rows[j].ns_max = cost.max_ns_per_joint_sample;
    }

    if (run.keep_estimates) {
        const auto file = run_folder::estimates_dir(in.output_dir) /
                          run_folder::kept_estimates_name(run.run_id);
        write_kept_estimates_csv(file, slice_window(estimation.estimates, in.keep_window));
    }
    return rows;
}

}  // namespace estbench

#include "tuning/tuning_job.hpp"

#include "matrix/run_identity.hpp"
#include "plugin_host/parameter_values.hpp"
#include "report/number_text.hpp"
#include "results/run_folder.hpp"
#include "runner/cell_worker.hpp"
#include "runner/child_process.hpp"
#include "runner/matrix_plan.hpp"
#include "runner/run_execution.hpp"
#include "scoring/scoring_truth.hpp"
#include "tuning/bound_widening.hpp"
#include "tuning/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace estbench {

std::vector<TuningObjective> tuning_objectives(const std::vector<Scenario>& scenarios,
                                               bool leave_one_scenario_out) {
    std::vector<TuningObjective> objectives;
    TuningObjective all{"all", "tuned_all", {}, {}};
    for (std::size_t s = 0; s < scenarios.size(); ++s) all.training_scenarios.push_back(s);
    all.scored_scenarios = all.training_scenarios;
    objectives.push_back(all);
    for (std::size_t s = 0; s < scenarios.size(); ++s)
        objectives.push_back({"self:" + scenarios[s].name, "tuned_self", {s}, {s}});
    if (leave_one_scenario_out && scenarios.size() >= 2)
        for (std::size_t s = 0; s < scenarios.size(); ++s) {
            TuningObjective o{"loso:" + scenarios[s].name, "loso", {}, {s}};
            for (std::size_t t = 0; t < scenarios.size(); ++t)
                if (t != s) o.training_scenarios.push_back(t);
            objectives.push_back(o);
        }
    return objectives;
}

std::string transfer_protocol(const std::string& objective_name) {
    const auto colon = objective_name.find(':');
    const std::string head = objective_name.substr(0, colon);
    return head == kLeaveOneSensorOut || head == kLeaveOneRateOut ? head : "";
}

std::string transfer_source(const std::string& objective_name) {
    const auto colon = objective_name.find(':');
    return colon == std::string::npos ? "" : objective_name.substr(colon + 1);
}

std::vector<TuningObjective> job_objectives(const std::vector<Scenario>& scenarios, const TuningSpec& spec,
                                            const TuningJob& job) {
    if (job.transferred.empty()) return tuning_objectives(scenarios, spec.leave_one_scenario_out);
    std::vector<std::size_t> every(scenarios.size());
    for (std::size_t s = 0; s < every.size(); ++s) every[s] = s;
    std::vector<TuningObjective> objectives;
    for (const ChosenConfiguration& c : job.transferred)
        objectives.push_back({c.objective, transfer_protocol(c.objective), every, every});
    return objectives;
}

std::vector<HeldOutRun> held_out_runs(const TuningContext& context, const TuningJob& job,
                                      const std::vector<ChosenConfiguration>& chosen) {
    const Matrix& matrix = context.matrix;
    const PluginLibrary& library = *context.libraries[job.plugin];
    const PluginInfo& info = library.info();
    const SensorModel& sensor = matrix.sensors[job.sensor];
    const double rate = matrix.rates_hz[job.rate];
    const std::string sensor_text = sensor_identity_text(sensor);
    const auto objectives = job_objectives(context.scenarios, context.spec, job);
    std::vector<HeldOutRun> runs;
    std::map<std::string, std::size_t> by_id;
    for (const TuningObjective& objective : objectives) {
        const auto c = std::find_if(chosen.begin(), chosen.end(),
                                    [&](const ChosenConfiguration& x) { return x.objective == objective.name; });
        if (c == chosen.end()) continue;
        for (std::size_t s : objective.scored_scenarios)
            for (std::uint64_t seed : context.spec.held_out_seeds) {
                const Scenario& scenario = context.scenarios[s];
                PlannedRun run;
                run.estimator = info.id;
                run.plugin_version = info.version;
                run.params = format_parameters(info, c->parameter_values);
                run.causal = info.is_causal;
                run.scenario = scenario.name;
                run.rate_hz = rate;
                run.sensor = sensor.name;
                run.seed = seed;
                run.joint_count = scenario.robot.joint_count();
                run.cell = s;  // the scenario index, for the worker
                run.run_id = run_id({run.estimator, run.plugin_version, info.sha256, run.params, scenario.name,
                                     scenario.content_hash, matrix.truth_rate_hz, rate, sensor_text,
                                     seed, matrix.scoring,
                                     // Tuning runs are never resumed or kept: no limits or
                                     // keep window in their ids.
                                     /*limits=*/"", /*keep=*/""});
                if (auto it = by_id.find(run.run_id); it != by_id.end()) {
                    runs[it->second].objectives.push_back(objective.name);
                    continue;
                }
                run.index = runs.size();
                by_id.emplace(run.run_id, runs.size());
                runs.push_back({run, c->parameter_values, {objective.name}});
            }
    }
    return runs;
}

namespace {

class ReportPipe {
public:
    explicit ReportPipe(int fd) : fd_(fd) {}
    void send(const std::string& line) {
        if (!write_all(fd_, line)) throw std::runtime_error("the tuning worker's pipe is closed");
    }

private:
    int fd_;
};

// Training measurements with a cache (a point measured once per scenario, whatever objective
// asks) and the replay of an earlier attempt's measurements.
class Measurer {
public:
    Measurer(const TuningContext& context, const TuningJob& job, const std::vector<Measurement>& replay,
             ReportPipe& pipe)
        : context_(context), job_(job), replay_(replay), pipe_(pipe),
          logs_(context.scenarios.size()) {}

    ObjectiveValue measure(const std::vector<double>& values, std::size_t scenario) {
        const auto key = std::make_pair(values, scenario);
        if (auto it = cache_.find(key); it != cache_.end()) return it->second;
        ObjectiveValue value;
        const std::size_t index = next_++;
        if (index < replay_.size()) {
            if (replay_[index].scenario != scenario)
                throw std::logic_error("tuning replay diverged at measurement " + std::to_string(index));
            value = replay_[index].value;
        } else {
            pipe_.send(begin_measurement_line(index, scenario));
            value = evaluate(values, scenario);
            pipe_.send(measurement_line({index, scenario, value}));
        }
        cache_.emplace(key, value);
        return value;
    }

private:
    ObjectiveValue evaluate(const std::vector<double>& values, std::size_t scenario) {
        const SensorModel& sensor = context_.matrix.sensors[job_.sensor];
        const double rate = context_.matrix.rates_hz[job_.rate];
        std::vector<TrainingLog>& logs = logs_[scenario];
        if (logs.empty())  // measured when first needed: a replayed job may need none
            for (std::uint64_t seed : context_.spec.training_seeds)
                logs.push_back(make_training_log(context_.truths[scenario], sensor, rate, seed));
        std::vector<const TrainingLog*> pointers;
        for (const TrainingLog& log : logs) pointers.push_back(&log);
        const EvaluationSettings settings{context_.spec.metric, context_.matrix.scoring.warmup_s};
        return evaluate_on_logs(context_.libraries[job_.plugin], values, sensor, pointers, settings);
    }

    const TuningContext& context_;
    const TuningJob& job_;
    const std::vector<Measurement>& replay_;
    ReportPipe& pipe_;
    std::vector<std::vector<TrainingLog>> logs_;
    std::map<std::pair<std::vector<double>, std::size_t>, ObjectiveValue> cache_;
    std::size_t next_ = 0;
};

struct ObjectivePoint {
    double value = 0.0;
    std::string per_scenario;
    std::string note;
};

}  // namespace

double combine_scenarios(const std::vector<double>& values, bool any_failed, ScenarioMean mean) {
    if (values.empty()) return kFailedObjective;
    if (mean == ScenarioMean::arithmetic) {
        double sum = 0.0;
        for (double v : values) sum += v;
        return sum / static_cast<double>(values.size());
    }
    if (any_failed) return kFailedObjective;
    double log_sum = 0.0;
    for (double v : values) log_sum += std::log(v);
    return std::exp(log_sum / static_cast<double>(values.size()));
}

int run_tuning_job(const TuningContext& context, const TuningJob& job,
                   const std::vector<Measurement>& replay, int report_fd) {
    ReportPipe pipe(report_fd);
    const PluginInfo& info = context.libraries[job.plugin]->info();
    const SearchSpace& space = context.spaces[job.plugin];
    const TuningBudget& budget = context.spec.budget;
    Measurer measurer(context, job, replay, pipe);

    const auto evaluate = [&](const std::vector<double>& values, const TuningObjective& objective) {
        ObjectivePoint point;
        std::vector<double> per_scenario;
        bool any_failed = false;
        for (std::size_t s : objective.training_scenarios) {
            const ObjectiveValue v = measurer.measure(values, s);
            per_scenario.push_back(v.value);
            any_failed = any_failed || !v.ok;
            point.per_scenario += (point.per_scenario.empty() ? "" : ";") + context.scenarios[s].name +
                                  "=" + number_text(v.value);
            if (!v.ok)
                point.note += (point.note.empty() ? "" : "; ") + context.scenarios[s].name + ": " + v.note;
        }
        point.value = combine_scenarios(per_scenario, any_failed, context.spec.scenario_mean);
        return point;
    };

    std::vector<ChosenConfiguration> chosen = job.transferred;
    for (const ChosenConfiguration& c : chosen) pipe.send(chosen_line(c));
    const std::vector<TuningObjective> objectives =
        job.transferred.empty() ? tuning_objectives(context.scenarios, context.spec.leave_one_scenario_out)
                                : std::vector<TuningObjective>{};

    // The shared global phase, on the all-scenario objective. Without a tuned parameter the
    // one configuration (defaults and fixed values) is evaluated once.
    std::vector<UnitEvaluation> global;
    if (!objectives.empty()) {
        const TuningObjective& all = objectives.front();
        if (space.size() > 0)
            global = global_search(space.size(), budget.global_evaluations, [&](const std::vector<double>& u) {
                return evaluate(space.values_at(u), all).value;
            });
        else
            global.push_back({{}, evaluate(space.base_values, all).value});
    }

    for (const TuningObjective& objective : objectives) {
        std::size_t number = 0;
        double best_value = 0.0;
        std::vector<double> best_values;
        const auto record = [&](const SearchSpace& in, const std::vector<double>& u, const std::string& phase) {
            const std::vector<double> values = in.values_at(u);
            const ObjectivePoint p = evaluate(values, objective);
            pipe.send(history_line({objective.name, phase, ++number, format_parameters(info, values), p.value,
                                    p.per_scenario, p.note}));
            if (number == 1 || p.value < best_value) {  // the first on ties
                best_value = p.value;
                best_values = values;
            }
            return p.value;
        };
        // A local refinement from the best of `history`, in `in`.
        const auto refine = [&](const SearchSpace& in, std::vector<UnitEvaluation> history, const std::string& phase) {
            if (in.size() == 0 || budget.local_evaluations == 0 || history.empty()) return;
            const std::vector<double> start = history[best_index(history)].point;
            local_search(start, budget.local_evaluations,
                         [&](const std::vector<double>& u) { return record(in, u, phase); });
        };
        // The global points under this objective: every scenario was measured there already.
        std::vector<UnitEvaluation> history;
        for (const UnitEvaluation& g : global) history.push_back({g.point, record(space, g.point, "global")});
        refine(space, history, "local");

        // A choice at an end of its range widens that end and searches this objective again
        // (a global phase of its own, then a local one), up to spec.max_widenings times.
        SearchSpace current = space;
        std::size_t widenings = 0;
        for (; widenings < context.spec.max_widenings; ++widenings) {
            const auto wider = widened_space(current, pinned_bounds(current, best_values, info), info);
            if (!wider) break;
            current = *wider;
            const std::string prefix = "widened" + std::to_string(widenings + 1) + "_";
            std::vector<UnitEvaluation> again =
                global_search(current.size(), budget.global_evaluations,
                              [&](const std::vector<double>& u) { return record(current, u, prefix + "global"); });
            refine(current, again, prefix + "local");
        }
        ChosenConfiguration c{objective.name, best_values, format_parameters(info, best_values), best_value, number,
                              current.description(),
                              at_bound_text(current, pinned_bounds(current, best_values, info), widenings)};
        pipe.send(chosen_line(c));
        chosen.push_back(std::move(c));
    }

    // Held-out scoring: full matrix runs of the chosen configurations on the held-out seeds.
    const Matrix& matrix = context.matrix;
    const SensorModel& sensor = matrix.sensors[job.sensor];
    const double rate = matrix.rates_hz[job.rate];
    const std::vector<HeldOutRun> runs = held_out_runs(context, job, chosen);
    std::map<std::pair<std::size_t, std::uint64_t>, std::vector<const HeldOutRun*>> by_log;
    for (const HeldOutRun& r : runs)
        if (!std::filesystem::exists(run_folder::run_result_file(context.tuning_dir, r.run.run_id)))
            by_log[{r.run.cell, r.run.seed}].push_back(&r);
    // Each scenario's truth prepared for scoring once, for all its held-out runs (as a cell's
    // worker does); if it cannot be, every run reports the error itself.
    std::map<std::size_t, std::unique_ptr<ScoringTruth>> scoring_truths;
    for (const auto& [key, log_runs] : by_log) {
        const std::size_t s = key.first;
        const auto [prepared, first] = scoring_truths.try_emplace(s);
        if (first) prepared->second = prepare_scoring_truth(context.truths[s]);
        const ScoringTruth* scoring_truth = prepared->second.get();
        PositionLog log;
        std::string measure_error;
        try {
            log = measure(context.truths[s], sensor, rate, key.second);
        } catch (const std::exception& e) {
            measure_error = std::string("measuring the held-out log failed: ") + e.what();
        }
        for (const HeldOutRun* r : log_runs) {
            pipe.send(begin_held_out_line(r->run.run_id));
            std::vector<RunRow> rows;
            if (!measure_error.empty()) {
                rows = failure_rows(r->run, RunStatus::error, measure_error);
            } else {
                ResolvedConfiguration configuration;
                configuration.library = context.libraries[job.plugin];
                configuration.plugin_id = info.id;
                configuration.plugin_version = info.version;
                configuration.parameter_values = r->parameter_values;
                configuration.params = r->run.params;
                configuration.causal = info.is_causal;
                const RunInputs inputs{r->run,         configuration, context.truths[s],
                                       log,            sensor,        matrix.scoring,
                                       TimeWindow{},   context.tuning_dir,
                                       scoring_truth};
                rows = execute_run(inputs);
            }
            write_run_result(context.tuning_dir, r->run, rows);
            pipe.send(end_held_out_line(r->run.run_id));
        }
    }
    pipe.send(std::string(kJobDoneLine) + "\n");
    return 0;
}

}  // namespace estbench

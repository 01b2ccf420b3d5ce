#include "tuning/tuned_leaderboard.hpp"

#include "plugin_host/parameter_values.hpp"
#include "report/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace estbench {

namespace {

std::string seed_text(const std::vector<std::uint64_t>& seeds) {
    std::string text;
    for (std::uint64_t s : seeds) text += (text.empty() ? "" : " ") + std::to_string(s);
    return text;
}

std::size_t column_index(const char* name) {
    const auto& columns = metric_columns();
    for (std::size_t c = 0; c < columns.size(); ++c)
        if (std::string(columns[c].name) == name) return c;
    return 0;
}

// The same estimator on the same scenario, rate and sensor (of any protocol).
bool same_cell(const TunedEntry& a, const TunedEntry& b) {
    return a.scenario == b.scenario && a.rate_hz == b.rate_hz && a.sensor == b.sensor && a.estimator == b.estimator;
}

// The held-out vel_rmse of every transfer row of `protocol` for `like`'s estimator and cell,
// against the cell's own tuned_all value.
TransferLoss transfer_loss(const std::vector<TunedEntry>& board, const TunedEntry& like, const char* protocol,
                           double all_vel_rmse) {
    TransferLoss loss;
    std::vector<double> losses;
    loss.worst_vel_rmse = loss.median_loss = loss.worst_loss = NAN;
    for (const TunedEntry& e : board) {
        if (e.protocol != protocol || !same_cell(e, like)) continue;
        ++loss.sources;
        const double v = e.metrics.empty() ? NAN : e.metrics[0].mean;
        if (std::isfinite(v)) losses.push_back(v / all_vel_rmse - 1.0);
        // A source without a score (its runs failed) is the worst.
        const bool worse = loss.sources == 1 || std::isnan(v) ||
                           (!std::isnan(loss.worst_vel_rmse) && v > loss.worst_vel_rmse);
        if (worse) {
            loss.worst_vel_rmse = v;
            loss.worst_source = transfer_source(e.objective);
        }
    }
    if (losses.empty()) return loss;
    loss.median_loss = median_of(losses);
    loss.worst_loss = loss.worst_vel_rmse / all_vel_rmse - 1.0;
    return loss;
}

}  // namespace

std::vector<TunedEntry> compute_tuned_leaderboard(
    const TuningContext& context, const std::vector<JobOutcome>& outcomes,
    const std::map<std::string, std::vector<RunRow>>& rows_by_run_id) {
    const Matrix& matrix = context.matrix;
    const auto& columns = metric_columns();
    const std::size_t ns_column = column_index("ns_per_sample");
    std::vector<TunedEntry> entries;
    for (const JobOutcome& outcome : outcomes) {
        const TuningJob& job = outcome.job;
        const auto& library = context.libraries[job.plugin];
        const std::vector<HeldOutRun> runs =
            library ? held_out_runs(context, job, outcome.chosen) : std::vector<HeldOutRun>{};
        for (const TuningObjective& objective : job_objectives(context.scenarios, context.spec, job)) {
            const std::string source = transfer_source(objective.name);
            std::string source_cell;  // a transfer's source: the other sensor, or the other rate
            if (objective.protocol == kLeaveOneSensorOut)
                source_cell = number_text(matrix.rates_hz[job.rate]) + " Hz " + source + ": ";
            else if (objective.protocol == kLeaveOneRateOut)
                source_cell = source + " Hz " + matrix.sensors[job.sensor].name + ": ";
            const auto chosen = std::find_if(outcome.chosen.begin(), outcome.chosen.end(),
                                             [&](const ChosenConfiguration& c) { return c.objective == objective.name; });
            for (std::size_t s : objective.scored_scenarios) {
                TunedEntry e;
                e.scenario = context.scenarios[s].name;
                e.rate_hz = matrix.rates_hz[job.rate];
                e.sensor = matrix.sensors[job.sensor].name;
                e.causal = library ? library->info().is_causal : true;
                e.protocol = objective.protocol;
                e.estimator = context.spec.plugins[job.plugin];
                e.objective = objective.name;
                for (std::size_t t : objective.training_scenarios)
                    e.trained_on += (e.trained_on.empty() ? "" : "+") + context.scenarios[t].name;
                e.trained_on = source_cell + e.trained_on;
                e.training_seeds = seed_text(context.spec.training_seeds);
                e.held_out_seeds = seed_text(context.spec.held_out_seeds);
                e.search_space = library ? context.spaces[job.plugin].description() : "";
                e.tuning_metric = std::string(tuning_metric_name(context.spec.metric));
                e.across_scenarios = std::string(scenario_mean_name(context.spec.scenario_mean));
                e.note = outcome.failure;
                std::vector<std::vector<double>> values(columns.size());
                if (chosen != outcome.chosen.end()) {
                    e.params = chosen->params;
                    e.at_bound = chosen->at_bound;
                    if (!chosen->search_space.empty()) e.search_space = chosen->search_space;
                    e.training_value = chosen->training_value;
                    e.evaluations = chosen->evaluations;
                    for (const HeldOutRun& r : runs) {
                        if (r.run.scenario != e.scenario || r.run.params != e.params) continue;
                        auto found = rows_by_run_id.find(r.run.run_id);
                        if (found == rows_by_run_id.end()) continue;
                        ++e.runs;
                        const auto& rows = found->second;
                        if (!std::all_of(rows.begin(), rows.end(), [](const RunRow& x) { return x.status == RunStatus::ok; })) {
                            ++e.failed;
                            if (e.note.empty() && !rows.empty()) e.note = rows.front().message;
                            continue;
                        }
                        std::vector<const RunRow*> by_joint;
                        for (const RunRow& row : rows) by_joint.push_back(&row);
                        std::sort(by_joint.begin(), by_joint.end(),
                                  [](const RunRow* a, const RunRow* b) { return a->joint < b->joint; });
                        for (const RunRow* row : by_joint)
                            for (std::size_t c = 0; c < columns.size(); ++c) values[c].push_back(columns[c].get(*row));
                    }
                }
                for (std::size_t c = 0; c < columns.size(); ++c) e.metrics.push_back(mean_with_ci95(values[c]));
                e.ns_per_sample_median = median_of(values[ns_column]);
                entries.push_back(std::move(e));
            }
        }
    }
    // Groups in matrix order: scenario, rate, sensor, then protocol; ranked by vel_rmse within.
    const auto scenario_index = [&](const std::string& name) {
        for (std::size_t s = 0; s < context.scenarios.size(); ++s)
            if (context.scenarios[s].name == name) return s;
        return context.scenarios.size();
    };
    const auto rate_index = [&](double r) {
        return static_cast<std::size_t>(std::find(matrix.rates_hz.begin(), matrix.rates_hz.end(), r) - matrix.rates_hz.begin());
    };
    const auto sensor_index = [&](const std::string& name) {
        for (std::size_t s = 0; s < matrix.sensors.size(); ++s)
            if (matrix.sensors[s].name == name) return s;
        return matrix.sensors.size();
    };
    const auto protocol_index = [](const std::string& p) {
        return p == "tuned_all" ? 0 : p == "tuned_self" ? 1 : p == "loso" ? 2 : p == kLeaveOneSensorOut ? 3 : 4;
    };
    // A transfer's rows are ranked among those from the same source cell.
    const auto source_index = [&](const TunedEntry& e) {
        const std::string source = transfer_source(e.objective);
        if (e.protocol == kLeaveOneSensorOut) return sensor_index(source);
        if (e.protocol == kLeaveOneRateOut) return rate_index(std::stod(source));
        return std::size_t{0};
    };
    const auto score = [](const TunedEntry& e) { return e.metrics.empty() ? NAN : e.metrics[0].mean; };
    const auto group = [&](const TunedEntry& e) {
        return std::make_tuple(scenario_index(e.scenario), rate_index(e.rate_hz), sensor_index(e.sensor),
                               protocol_index(e.protocol), source_index(e), !e.causal);
    };
    std::stable_sort(entries.begin(), entries.end(), [&](const TunedEntry& a, const TunedEntry& b) {
        if (group(a) != group(b)) return group(a) < group(b);
        const bool as = std::isfinite(score(a)), bs = std::isfinite(score(b));
        if (as != bs) return as;
        if (as && score(a) != score(b)) return score(a) < score(b);
        return false;
    });
    std::size_t rank = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (i == 0 || group(entries[i]) != group(entries[i - 1])) rank = 0;
        if (std::isfinite(score(entries[i]))) entries[i].rank = ++rank;
    }
    return entries;
}

std::vector<RobustnessRow> compute_robustness(const std::vector<TunedEntry>& board) {
    std::vector<RobustnessRow> rows;
    const auto find = [&](const TunedEntry& like, const char* protocol) -> const TunedEntry* {
        for (const TunedEntry& e : board)
            if (e.protocol == protocol && same_cell(e, like)) return &e;
        return nullptr;
    };
    // Matrix order: rate, sensor, estimator (first appearance), scenario.
    std::vector<const TunedEntry*> selves;
    for (const TunedEntry& e : board)
        if (e.protocol == "tuned_self") selves.push_back(&e);
    for (const TunedEntry* self : selves) {
        const TunedEntry* loso = find(*self, "loso");
        const TunedEntry* all = find(*self, "tuned_all");
        RobustnessRow r;
        r.rate_hz = self->rate_hz;
        r.sensor = self->sensor;
        r.estimator = self->estimator;
        r.scenario = self->scenario;
        r.self_vel_rmse = self->metrics[0].mean;
        r.loso_vel_rmse = loso ? loso->metrics[0].mean : NAN;
        r.all_vel_rmse = all ? all->metrics[0].mean : NAN;
        r.loso_loss = r.loso_vel_rmse / r.self_vel_rmse - 1.0;
        r.all_loss = r.all_vel_rmse / r.self_vel_rmse - 1.0;
        r.lo_sensor = transfer_loss(board, *self, kLeaveOneSensorOut, r.all_vel_rmse);
        r.lo_rate = transfer_loss(board, *self, kLeaveOneRateOut, r.all_vel_rmse);
        rows.push_back(r);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const RobustnessRow& a, const RobustnessRow& b) {
        return std::tie(a.rate_hz, a.sensor, a.estimator, a.scenario) <
               std::tie(b.rate_hz, b.sensor, b.estimator, b.scenario);
    });
    return rows;
}

}  // namespace estbench

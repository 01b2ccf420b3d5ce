#include "results/leaderboard.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <tuple>

namespace estbench {

namespace {

std::string exact(double value) {
    char text[32];
    auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

std::string run_key(const std::string& estimator, const std::string& params,
                    const std::string& scenario, double rate_hz, const std::string& sensor,
                    std::uint64_t seed) {
    return estimator + '\x1f' + params + '\x1f' + scenario + '\x1f' + exact(rate_hz) + '\x1f' +
           sensor + '\x1f' + std::to_string(seed);
}

struct Accumulator {
    LeaderboardEntry entry;
    std::size_t first_plan_index = 0;
    std::vector<std::vector<double>> values;  // per metric column
};

}  // namespace

std::vector<LeaderboardEntry> compute_leaderboard(const std::vector<PlannedRun>& plan,
                                                  const std::vector<RunRow>& rows) {
    std::map<std::string, std::vector<const RunRow*>> rows_by_run;
    for (const RunRow& row : rows)
        rows_by_run[run_key(row.estimator, row.params, row.scenario, row.rate_hz, row.sensor,
                            row.seed)]
            .push_back(&row);

    const auto& columns = metric_columns();
    std::vector<std::string> group_order;
    std::map<std::string, std::vector<Accumulator>> groups;
    for (const PlannedRun& run : plan) {
        auto found = rows_by_run.find(
            run_key(run.estimator, run.params, run.scenario, run.rate_hz, run.sensor, run.seed));
        if (found == rows_by_run.end()) continue;  // no result (another shard, or not run yet)
        const std::string group_key = run.scenario + '\x1f' + exact(run.rate_hz) + '\x1f' + run.sensor;
        auto [group, inserted] = groups.try_emplace(group_key);
        if (inserted) group_order.push_back(group_key);
        auto& accumulators = group->second;
        auto entry = std::find_if(accumulators.begin(), accumulators.end(), [&](const Accumulator& a) {
            return a.entry.estimator == run.estimator && a.entry.params == run.params;
        });
        if (entry == accumulators.end()) {
            Accumulator a;
            a.entry.scenario = run.scenario;
            a.entry.rate_hz = run.rate_hz;
            a.entry.sensor = run.sensor;
            a.entry.causal = run.causal;
            a.entry.estimator = run.estimator;
            a.entry.params = run.params;
            a.first_plan_index = run.index;
            a.values.resize(columns.size());
            accumulators.push_back(std::move(a));
            entry = accumulators.end() - 1;
        }
        const std::vector<const RunRow*>& run_rows = found->second;
        entry->entry.runs += 1;
        const bool ok = std::all_of(run_rows.begin(), run_rows.end(),
                                    [](const RunRow* r) { return r->status == RunStatus::ok; });
        if (!ok) {
            entry->entry.failed += 1;
            continue;
        }
        std::vector<const RunRow*> by_joint = run_rows;
        std::sort(by_joint.begin(), by_joint.end(),
                  [](const RunRow* a, const RunRow* b) { return a->joint < b->joint; });
        for (const RunRow* row : by_joint)
            for (std::size_t c = 0; c < columns.size(); ++c)
                entry->values[c].push_back(columns[c].get(*row));
    }

    std::size_t ns_column = 0, p99_column = 0, max_column = 0, rest_max_column = 0;
    for (std::size_t c = 0; c < columns.size(); ++c) {
        const std::string name = columns[c].name;
        if (name == "ns_per_sample") ns_column = c;
        if (name == "ns_p99") p99_column = c;
        if (name == "ns_max") max_column = c;
        if (name == "vel_rest_max_abs") rest_max_column = c;
    }

    std::vector<LeaderboardEntry> board;
    for (const std::string& key : group_order) {
        std::vector<Accumulator>& accumulators = groups[key];
        for (Accumulator& a : accumulators) {
            for (std::size_t c = 0; c < columns.size(); ++c)
                a.entry.metrics.push_back(mean_with_ci95(a.values[c]));
            a.entry.ns_per_sample_median = median_of(a.values[ns_column]);
            a.entry.ns_p99_median = median_of(a.values[p99_column]);
            a.entry.ns_max_max = max_of(a.values[max_column]);
            a.entry.vel_rest_max_abs_max = max_of(a.values[rest_max_column]);
        }
        // Causal first; then ranked by mean velocity RMSE (column 0); unscored last.
        auto score = [](const Accumulator& a) { return a.entry.metrics[0].mean; };
        std::stable_sort(accumulators.begin(), accumulators.end(),
                         [&](const Accumulator& x, const Accumulator& y) {
                             if (x.entry.causal != y.entry.causal) return x.entry.causal;
                             const bool xs = std::isfinite(score(x)), ys = std::isfinite(score(y));
                             if (xs != ys) return xs;
                             if (xs && score(x) != score(y)) return score(x) < score(y);
                             return x.first_plan_index < y.first_plan_index;
                         });
        std::size_t rank_causal = 0, rank_noncausal = 0;
        for (Accumulator& a : accumulators) {
            if (std::isfinite(score(a)))
                a.entry.rank = a.entry.causal ? ++rank_causal : ++rank_noncausal;
            board.push_back(std::move(a.entry));
        }
    }
    return board;
}

}  // namespace estbench

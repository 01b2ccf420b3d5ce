// From the jobs' chosen configurations and held-out run rows to the tuned leaderboard (one
// entry per chosen configuration and scored scenario) and the robustness rows.
#pragma once

#include "results/run_row.hpp"
#include "tuning/tuned_entry.hpp"
#include "tuning/tuning_job.hpp"

#include <map>
#include <string>
#include <vector>

namespace estbench {

struct JobOutcome {
    TuningJob job;
    bool finished = false;     // the worker reported END
    std::string failure;       // why not, when not
    std::vector<HistoryRecord> history;
    std::vector<ChosenConfiguration> chosen;
    std::size_t restarts = 0;  // workers that died and were restarted
    double wall_time_s = 0.0;
};

// `rows_by_run_id`: the held-out result rows found (all joints of a run). Entries are grouped
// by (scenario, rate, sensor, protocol) in matrix order and ranked within each group.
std::vector<TunedEntry> compute_tuned_leaderboard(
    const TuningContext& context, const std::vector<JobOutcome>& outcomes,
    const std::map<std::string, std::vector<RunRow>>& rows_by_run_id);

std::vector<RobustnessRow> compute_robustness(const std::vector<TunedEntry>& board);

}  // namespace estbench

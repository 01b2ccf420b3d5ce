#include "runner/aggregation.hpp"

#include "report/kept_estimates.hpp"
#include "report/leaderboard_csv.hpp"
#include "report/runs_csv.hpp"
#include "results/leaderboard.hpp"
#include "results/run_folder.hpp"
#include "results/run_folder_reader.hpp"

#include <optional>
#include <set>
#include <system_error>

namespace estbench {

namespace fs = std::filesystem;

namespace {

bool same_file(const fs::path& a, const fs::path& b) {
    std::error_code error;
    return fs::equivalent(a, b, error);
}

// Copies `from` to `to` unless they are the same file; through a temporary name, so that a
// reader never sees half a file.
void copy_into(const fs::path& from, const fs::path& to) {
    if (same_file(from, to)) return;
    fs::create_directories(to.parent_path());
    // (Built with += : GCC 12 gives a false -Wrestrict for "." + string + ".copy".)
    std::string name = ".";
    name += to.filename().string();
    name += ".copy";
    const fs::path temporary = to.parent_path() / name;
    fs::copy_file(from, temporary, fs::copy_options::overwrite_existing);
    fs::rename(temporary, to);
}

std::string joined_lines(const std::vector<std::string>& lines) {
    std::string text = std::to_string(lines.size()) + " damaged file" + (lines.size() == 1 ? "" : "s") + ":";
    for (const std::string& line : lines) text += "\n  " + line;
    return text;
}

}  // namespace

DamagedFilesError::DamagedFilesError(std::vector<std::string> problems)
    : RunFolderError(joined_lines(problems)), problems_(std::move(problems)) {}

AggregationSummary aggregate_results(const std::vector<PlannedRun>& plan,
                                     const std::vector<bool>& expected,
                                     const std::vector<fs::path>& sources,
                                     const fs::path& output_dir) {
    AggregationSummary summary;
    std::vector<RunRow> rows;
    std::vector<KeptEstimatesEntry> kept;
    std::set<std::string> scenarios_kept;
    std::vector<std::string> damaged;
    std::vector<std::pair<fs::path, fs::path>> kept_copies;  // from, to: once nothing is damaged
    for (const PlannedRun& run : plan) {
        if (!expected[run.index]) continue;
        ++summary.expected;
        std::optional<std::vector<RunRow>> result;
        bool bad = false;
        for (const fs::path& source : sources) {
            try {
                result = read_run_result(source, run);
            } catch (const RunFolderError& e) {
                damaged.emplace_back(e.what());
                bad = true;
                break;
            }
            if (result) break;
        }
        if (bad || !result) continue;
        ++summary.found;
        const RunStatus status = result->front().status;
        ++summary.by_status[std::string(run_status_name(status))];
        rows.insert(rows.end(), result->begin(), result->end());
        if (!run.keep_estimates || status != RunStatus::ok) continue;
        const std::string name = run_folder::kept_estimates_name(run.run_id);
        for (const fs::path& source : sources) {
            const fs::path file = run_folder::estimates_dir(source) / name;
            std::error_code error;
            if (!fs::is_regular_file(file, error)) continue;
            if (const std::string problem = kept_estimates_problem(source, run); !problem.empty()) {
                damaged.push_back(problem);
                break;
            }
            kept_copies.emplace_back(file, run_folder::estimates_dir(output_dir) / name);
            kept.push_back({run.estimator, run.params, run.scenario, run.rate_hz, run.sensor,
                            run.seed, name});
            scenarios_kept.insert(run.scenario);
            break;
        }
    }
    if (!damaged.empty()) throw DamagedFilesError(damaged);
    for (const auto& [from, to] : kept_copies) copy_into(from, to);
    fs::create_directories(output_dir);
    write_runs_csv(run_folder::runs_csv(output_dir), rows);
    write_leaderboard_csv(run_folder::leaderboard_csv(output_dir), compute_leaderboard(plan, rows));
    if (!kept.empty()) {
        fs::create_directories(run_folder::estimates_dir(output_dir));
        write_estimates_index(run_folder::estimates_index(output_dir), kept);
        for (const std::string& scenario : scenarios_kept)
            for (const fs::path& source : sources) {
                const fs::path truth = run_folder::truth_window_file(source, scenario);
                std::error_code error;
                if (fs::is_regular_file(truth, error)) {
                    copy_into(truth, run_folder::truth_window_file(output_dir, scenario));
                    break;
                }
            }
    }
    return summary;
}

}  // namespace estbench

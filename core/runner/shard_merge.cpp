#include "runner/shard_merge.hpp"

#include "matrix/shard.hpp"
#include "report/atomic_file.hpp"
#include "report/provenance_json.hpp"
#include "results/end_record.hpp"
#include "results/run_folder.hpp"
#include "results/run_folder_reader.hpp"
#include "runner/folder_lock.hpp"
#include "runner/host_facts.hpp"
#include "runner/aggregation.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

namespace estbench {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw RunFolderError(file.string() + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Shard shard_of(const fs::path& dir) {
    const fs::path file = run_folder::shard_file(dir);
    std::error_code error;
    if (!fs::exists(file, error)) return Shard{};
    std::string text = read_text(file);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    try {
        return parse_shard(text);
    } catch (const ShardError& e) {
        throw RunFolderError(file.string() + ": " + e.what());
    }
}

void copy_atomically(const fs::path& from, const fs::path& to) {
    std::error_code error;
    if (fs::equivalent(from, to, error)) return;
    write_file_atomically(to, read_text(from));
}

}  // namespace

MergeSummary merge_run_folders(const MergeOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    if (options.sources.empty()) throw RunFolderError("no run folder given");
    const fs::path out = options.output_dir.empty() ? options.sources.front() : options.output_dir;

    const fs::path first_plan = run_folder::plan_file(options.sources.front());
    if (!fs::exists(first_plan))
        throw RunFolderError(options.sources.front().string() +
                             " is not a run folder of `estbench run` (it has no plan.csv)");
    const FolderLock lock(out);
    std::error_code error;
    const std::string plan_text = read_text(first_plan);
    const std::vector<PlannedRun> plan = read_plan(first_plan);
    std::vector<bool> expected(plan.size(), false);
    std::vector<std::string> shards;
    std::map<std::string, fs::path> folder_of_shard;
    std::vector<fs::path> seen_folders;
    for (const fs::path& source : options.sources) {
        for (const fs::path& seen : seen_folders)
            if (fs::equivalent(seen, source, error))
                throw RunFolderError("the run folder " + source.string() + " is given twice" +
                                     (seen.string() == source.string() ? "" : " (also as " + seen.string() + ")"));
        seen_folders.push_back(source);
        const fs::path plan_file = run_folder::plan_file(source);
        if (!fs::exists(plan_file, error))
            throw RunFolderError(source.string() + " is not a run folder of `estbench run` (it has no plan.csv)");
        if (read_text(plan_file) != plan_text)
            throw RunFolderError(plan_file.string() + " differs from " + first_plan.string() +
                                 ": the folders are not shards of one matrix run (same matrix, "
                                 "scenarios and plugins)");
        const Shard shard = shard_of(source);
        shards.push_back(shard.text());
        if (auto [it, inserted] = folder_of_shard.emplace(shard.text(), source); !inserted)
            throw RunFolderError("duplicate shard: " + it->second.string() + " and " + source.string() +
                                 " both hold shard " + shard.text() +
                                 " of the matrix (give each shard's folder once)");
        for (const PlannedRun& run : plan)
            if (shard.contains_cell(run.cell)) expected[run.index] = true;
    }
    bool covers_all = true;
    for (bool e : expected) covers_all = covers_all && e;

    // The output becomes a run folder of its own: plan, matrix copy, shard, result files.
    fs::create_directories(run_folder::runs_dir(out));
    write_file_atomically(run_folder::plan_file(out), plan_text);
    const fs::path matrix_copy = run_folder::matrix_copy(options.sources.front());
    if (fs::exists(matrix_copy, error)) copy_atomically(matrix_copy, run_folder::matrix_copy(out));
    if (covers_all) write_file_atomically(run_folder::shard_file(out), "1/1\n");
    // A damaged source file is not copied: the aggregation then finds it where it is, and names
    // it with every other damaged file (kept estimates too) instead of making fewer rows.
    std::vector<std::pair<fs::path, fs::path>> copies;
    for (const PlannedRun& run : plan) {
        if (!expected[run.index]) continue;
        for (const fs::path& source : options.sources) {
            const fs::path file = run_folder::run_result_file(source, run.run_id);
            if (fs::is_regular_file(file, error)) {
                if (check_end_record_file(file).ok())
                    copies.emplace_back(file, run_folder::run_result_file(out, run.run_id));
                break;
            }
        }
    }
    for (const auto& [from, to] : copies) copy_atomically(from, to);

    MergeSummary summary;
    summary.coverage = covers_all ? "1/1" : "partial";
    summary.shards = shards;
    summary.runs_not_covered = static_cast<std::size_t>(std::count(expected.begin(), expected.end(), false));
    std::vector<fs::path> sources{out};  // results were copied into `out`; kept files may not be
    sources.insert(sources.end(), options.sources.begin(), options.sources.end());
    summary.aggregation = aggregate_results(plan, expected, sources, out);

    // Re-aggregating a folder in place keeps the provenance of the run that made it.
    for (const fs::path& source : options.sources)
        if (fs::equivalent(source, out, error) && fs::exists(run_folder::provenance_json(out), error))
            return summary;

    const BuildAndHost facts = build_and_host();
    Provenance p;
    p.estbench_version = facts.estbench_version;
    p.git_commit = facts.git_commit;
    p.git_state = facts.git_state;
    p.command_line = options.command_line;
    p.date_utc = utc_now_iso8601();
    p.host_name = facts.host_name;
    p.host_cpu = facts.host_cpu;
    p.host_logical_cpus = facts.logical_cpus;
    p.compiler = facts.compiler;
    p.build_type = facts.build_type;
    p.shard = options.sources.size() == 1 ? shard_of(options.sources.front()).text() : "merged";
    p.runs_planned = summary.aggregation.expected;
    p.runs_missing = summary.aggregation.missing();
    p.runs_by_status = summary.aggregation.by_status;
    for (const MetricColumn& c : metric_columns())
        if (c.host_dependent) p.host_dependent_columns.emplace_back(c.name);
    p.clock_overhead_ns = steady_clock_overhead_ns();
    for (const fs::path& source : options.sources) {
        p.merged_from.push_back(source.string());
        const fs::path file = run_folder::provenance_json(source);
        if (!fs::exists(file, error)) {
            p.merged_provenance_json.push_back("null");
            continue;
        }
        std::string text = read_text(file);
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
        p.merged_provenance_json.push_back(text.empty() ? "null" : text);
    }
    p.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_provenance_json(run_folder::provenance_json(out), p);
    return summary;
}

}  // namespace estbench

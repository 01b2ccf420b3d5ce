// `estbench leaderboard DIR...`: merges shard folders of one matrix run (or re-aggregates one
// folder) into runs.csv, leaderboard.csv and provenance.json.
#include "cli/command_line_text.hpp"
#include "cli/commands.hpp"
#include "runner/shard_merge.hpp"

#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <vector>

namespace estbench::cli {

namespace {
// Exit status when the folders lack results of some planned runs (outputs are still written).
constexpr int kIncompleteExitStatus = 3;
// Exit status when result or kept-estimates files are damaged (no table is written).
constexpr int kDamagedExitStatus = 5;
}  // namespace

void register_leaderboard_command(CLI::App& app, CommandAction& action) {
    auto sources = std::make_shared<std::vector<std::string>>();
    auto output = std::make_shared<std::string>();
    CLI::App* command = app.add_subcommand(
        "leaderboard", "Merge the run folders of a sharded matrix run (or re-aggregate one) into "
                       "runs.csv and leaderboard.csv");
    command->add_option("folders", *sources, "Run folders written by `estbench run`")
        ->required()
        ->check(CLI::ExistingDirectory);
    command->add_option("-o,--output", *output,
                        "Merged run folder (required with more than one folder; default: the "
                        "one folder, re-aggregated in place)");
    command->callback([&action, sources, output] {
        action = [sources, output] {
            if (sources->size() > 1 && output->empty()) {
                spdlog::error("estbench leaderboard: give -o DIR for the merged results of {} folders",
                              sources->size());
                return 2;
            }
            MergeOptions options;
            for (const auto& s : *sources) options.sources.emplace_back(s);
            options.output_dir = *output;
            options.command_line = command_line_text();
            MergeSummary summary;
            try {
                summary = merge_run_folders(options);
            } catch (const DamagedFilesError& e) {
                for (const std::string& problem : e.problems()) spdlog::error("{}", problem);
                spdlog::error("{} damaged file{}: no table was written. `estbench run ... --resume` "
                              "in the folder that made them runs those runs again",
                              e.problems().size(), e.problems().size() == 1 ? "" : "s");
                return kDamagedExitStatus;
            }
            const auto& a = summary.aggregation;
            const std::string out = output->empty() ? sources->front() : *output;
            if (a.missing() > 0) {
                spdlog::error("{} of the {} runs of the given shards have no result (unfinished? "
                              "finish them with `estbench run ... --resume`); the tables in {} "
                              "cover the other {}",
                              a.missing(), a.expected, out, a.found);
                return kIncompleteExitStatus;
            }
            if (sources->size() > 1 && summary.runs_not_covered > 0) {
                std::string shards;
                for (const auto& s : summary.shards) shards += (shards.empty() ? "" : ", ") + s;
                spdlog::error("the folders hold shards {} only: {} runs of the matrix have no result "
                              "in them; the tables in {} cover the other {}",
                              shards, summary.runs_not_covered, out, a.found);
                return kIncompleteExitStatus;
            }
            spdlog::info("{} runs merged into {} (runs.csv, leaderboard.csv)", a.found, out);
            return 0;
        };
    });
}

}  // namespace estbench::cli

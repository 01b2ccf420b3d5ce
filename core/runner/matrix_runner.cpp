#include "runner/matrix_runner.hpp"

#include "hashing/sha256.hpp"
#include "matrix/matrix_file.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "report/atomic_file.hpp"
#include "report/truth_csv.hpp"
#include "report/kept_estimates.hpp"
#include "report/number_text.hpp"
#include "report/plan_csv.hpp"
#include "report/provenance_json.hpp"
#include "results/run_folder.hpp"
#include "results/run_folder_reader.hpp"
#include "runner/cell_worker.hpp"
#include "runner/child_process.hpp"
#include "runner/folder_lock.hpp"
#include "runner/host_failure.hpp"
#include "runner/host_facts.hpp"
#include "runner/matrix_plan.hpp"
#include "runner/progress.hpp"
#include "runner/run_execution.hpp"
#include "runner/run_settings.hpp"
#include "runner/temporary_files.hpp"
#include "runner/truth_cache.hpp"
#include "scoring/scoring_truth.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include <poll.h>

namespace estbench {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string run_label(const PlannedRun& run) {
    return run.estimator + (run.params.empty() ? "" : " (" + run.params + ")") + " on " +
           run.scenario + " at " + number_text(run.rate_hz) + " Hz, sensor " + run.sensor +
           ", seed " + std::to_string(run.seed);
}

// Set by SIGINT/SIGTERM: the scheduler stops its workers and the run says how to resume.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal_number) {
    if (g_stop_signal != 0) {  // a second one: stop at once
        ::signal(signal_number, SIG_DFL);
        ::raise(signal_number);
    }
    g_stop_signal = signal_number;
}

// SIGINT and SIGTERM handled (not restarted, so that poll() returns) while the run works.
class StopSignals {
public:
    StopSignals() {
        g_stop_signal = 0;
        struct sigaction action {};
        action.sa_handler = on_stop_signal;
        sigemptyset(&action.sa_mask);
        ::sigaction(SIGINT, &action, &old_int_);
        ::sigaction(SIGTERM, &action, &old_term_);
    }
    ~StopSignals() {
        ::sigaction(SIGINT, &old_int_, nullptr);
        ::sigaction(SIGTERM, &old_term_, nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
};

// Temporary files of writers that were killed (a run at its time limit, a killed runner), in
// every folder of the run folder and in the truth cache. A cache outside the run folder may be
// shared with runs still writing: there only the leftovers of dead writers go.
void remove_leftovers(const fs::path& dir, const fs::path& cache_dir) {
    for (const fs::path& folder : {dir, run_folder::runs_dir(dir), run_folder::estimates_dir(dir),
                                   run_folder::truth_dir(dir), run_folder::default_cache_dir(dir)})
        remove_temporary_files(folder, TemporaryFileOwners::any);
    const fs::path relative = cache_dir.lexically_relative(dir);
    const bool inside = !relative.empty() && *relative.begin() != "..";
    remove_temporary_files(cache_dir, inside ? TemporaryFileOwners::any
                                             : TemporaryFileOwners::dead_on_this_host);
}

// The command that finishes this run: the command line given, with --resume.
std::string resume_command(const MatrixRunOptions& options, const fs::path& dir) {
    std::string command = options.command_line;
    if (command.empty()) command = "estbench run " + options.matrix_file.string() + " -o " + dir.string();
    if (command.find("--resume") == std::string::npos) command += " --resume";
    return command;
}

// Refuses a folder that already holds a run unless resuming; then writes the plan, a copy of
// the matrix and the shard, and removes temporary files left by a killed run.
void prepare_folder(const MatrixRunOptions& options, const MatrixPlan& plan, const fs::path& dir,
                    const fs::path& cache_dir, const std::string& plan_text,
                    const std::string& settings_text) {
    const fs::path plan_file = run_folder::plan_file(dir);
    std::error_code error;
    if (fs::exists(plan_file, error)) {
        if (!options.resume)
            throw RunnerError(dir.string() + " already holds a matrix run (" + plan_file.string() +
                              " exists). Pass --resume to finish it, or choose another folder "
                              "with -o (or delete this one) to start over.");
        if (read_text(plan_file) != plan_text)
            spdlog::warn("{}: the matrix, its scenarios or the plugins changed since this folder "
                         "was started; runs that are no longer planned are ignored",
                         plan_file.string());
        // Each of these is in the run ids (or the truth cache key): the runs it decides are new
        // runs and are run again; their old results stay in runs/ but are left out of the tables.
        const fs::path settings = run_folder::settings_file(dir);
        if (fs::exists(settings, error))
            for (const std::string& change : run_settings_changes(read_text(settings), settings_text))
                spdlog::warn("{}: changed since this folder was started: {}; the runs it decides are "
                             "run again under the new setting", settings.string(), change);
    }
    fs::create_directories(run_folder::runs_dir(dir));
    fs::create_directories(run_folder::estimates_dir(dir));
    fs::create_directories(run_folder::truth_dir(dir));
    remove_leftovers(dir, cache_dir);
    write_file_atomically(run_folder::matrix_copy(dir), read_text(plan.matrix.file));
    write_file_atomically(run_folder::plan_file(dir), plan_text);
    write_file_atomically(run_folder::settings_file(dir), settings_text);
    write_file_atomically(run_folder::shard_file(dir), options.shard.text() + "\n");
}

struct TruthState {
    enum class Stage { not_needed, queued, simulating, ready, failed };
    Stage stage = Stage::not_needed;
    KinematicSeries truth;
    std::string error;
    fs::path cache_file;
    // The truth prepared for scoring, built at the scenario's first cell and shared by all of
    // them through fork (each cell built its own copy before); null if it cannot be built.
    std::unique_ptr<ScoringTruth> scoring;
    bool scoring_tried = false;
};

// The parent's side of the run: which work remains, the worker processes, progress.
class Scheduler {
public:
    Scheduler(const MatrixPlan& plan, const fs::path& dir, const fs::path& cache_dir,
              std::size_t jobs, ProgressReporter& progress,
              std::map<std::size_t, std::vector<std::size_t>> pending_by_cell,
              const std::set<std::size_t>& kept_scenarios)
        : plan_(plan), dir_(dir), jobs_(jobs), progress_(progress),
          pending_by_cell_(std::move(pending_by_cell)), kept_scenarios_(kept_scenarios),
          truths_(plan.scenarios.size()) {
        for (std::size_t s = 0; s < plan.scenarios.size(); ++s)
            truths_[s].cache_file = truth_cache_file(cache_dir, plan.scenarios[s].content_hash,
                                                     plan.matrix.truth_rate_hz);
        for (const auto& [cell, runs] : pending_by_cell_) cell_queue_.push_back(cell);
    }

    // Loads or schedules the truth of every scenario that has work or a truth window to write.
    void request_truths(const std::set<std::size_t>& scenarios) {
        for (std::size_t s : scenarios) {
            TruthState& state = truths_[s];
            if (auto cached = load_truth(state.cache_file)) {
                state.truth = std::move(*cached);
                state.stage = TruthState::Stage::ready;
                truth_ready(s);
            } else {
                state.stage = TruthState::Stage::queued;
                truth_queue_.push_back(s);
            }
        }
    }

    std::size_t executed() const { return executed_; }

    // A descriptor the worker processes must not hold (the run folder's lock).
    void close_in_workers(int fd) { inherited_fds_.push_back(fd); }

    // Runs everything queued. Throws HostError at a host failure and RunInterrupted at SIGINT
    // or SIGTERM, after stopping every worker: the runs they did not finish have no result.
    void run() {
        while (!truth_queue_.empty() || !cell_queue_.empty() || !running_.empty()) {
            if (g_stop_signal != 0 || !host_failure_.empty()) {
                running_.clear();  // kills and reaps each worker (~ChildProcess)
                if (!host_failure_.empty()) throw HostError(host_failure_);
                throw RunInterrupted(g_stop_signal, "");
            }
            start_what_we_can();
            if (running_.empty()) {
                if (!truth_queue_.empty() || !cell_queue_.empty())
                    throw std::logic_error("scheduler: work left but nothing can start");
                break;
            }
            wait_and_collect();
            progress_.tick();
        }
        if (!host_failure_.empty()) throw HostError(host_failure_);
        if (g_stop_signal != 0) throw RunInterrupted(g_stop_signal, "");
    }

private:
    struct Running {
        ChildProcess child;
        bool is_truth = false;
        std::size_t index = 0;  // scenario (truth) or cell
        std::set<std::size_t> reported;
    };

    std::vector<int> open_fds() const {
        std::vector<int> fds = inherited_fds_;
        for (const Running& r : running_)
            if (r.child.fd() >= 0) fds.push_back(r.child.fd());
        return fds;
    }

    void start_what_we_can() {
        while (running_.size() < jobs_ && host_failure_.empty() && g_stop_signal == 0) {
            if (!truth_queue_.empty()) {
                const std::size_t s = truth_queue_.front();
                truth_queue_.erase(truth_queue_.begin());
                start_truth(s);
                continue;
            }
            auto next = std::find_if(cell_queue_.begin(), cell_queue_.end(), [&](std::size_t c) {
                const auto stage = truths_[plan_.cells[c].scenario].stage;
                return stage == TruthState::Stage::ready || stage == TruthState::Stage::failed;
            });
            if (next == cell_queue_.end()) return;
            const std::size_t cell = *next;
            cell_queue_.erase(next);
            const TruthState& truth = truths_[plan_.cells[cell].scenario];
            if (truth.stage == TruthState::Stage::failed) {
                for (std::size_t index : pending_by_cell_[cell]) {
                    const PlannedRun& run = plan_.runs[index];
                    write_run_result(dir_, run, failure_rows(run, RunStatus::error, truth.error));
                    finished_run(index, RunStatus::error, truth.error);
                }
                progress_.cell_finished();
                continue;
            }
            start_cell(cell);
        }
    }

    void start_truth(std::size_t s) {
        const Scenario& scenario = plan_.scenarios[s];
        TruthState& state = truths_[s];
        state.stage = TruthState::Stage::simulating;
        progress_.note("simulating the truth of '" + scenario.name + "' at " +
                       number_text(plan_.matrix.truth_rate_hz) + " Hz");
        const double rate = plan_.matrix.truth_rate_hz;
        const fs::path file = state.cache_file;
        Running r{ChildProcess::start(
                      [&scenario, rate, file](int fd) {
                          SimulationResult result;
                          try {
                              result = simulate_scenario(scenario, rate);
                          } catch (const std::exception& e) {
                              write_all(fd, e.what());
                              return 1;
                          }
                          // A truth that cannot be cached is the host's failure, not the scenario's.
                          try {
                              fs::create_directories(file.parent_path());
                              save_truth(file, result.truth);
                              write_all(fd, "simulated in " + number_text(result.wall_time_s) + " s\n");
                              return 0;
                          } catch (const std::exception& e) {
                              write_all(fd, std::string(kHostFailurePrefix) + e.what());
                              return kHostFailureExitCode;
                          }
                      },
                      open_fds()),
                  true, s, {}};
        running_.push_back(std::move(r));
    }

    void start_cell(std::size_t cell) {
        TruthState& truth = truths_[plan_.cells[cell].scenario];
        if (!truth.scoring_tried) {
            truth.scoring_tried = true;
            truth.scoring = prepare_scoring_truth(truth.truth);
        }
        const CellJob job{plan_, cell, pending_by_cell_[cell], truth.truth, dir_, truth.scoring.get()};
        Running r{ChildProcess::start([job](int fd) { return run_cell(job, fd); }, open_fds()),
                  false, cell, {}};
        running_.push_back(std::move(r));
    }

    void wait_and_collect() {
        std::vector<pollfd> fds;
        for (const Running& r : running_) fds.push_back({r.child.fd(), POLLIN, 0});
        ::poll(fds.data(), fds.size(), 200);
        for (auto it = running_.begin(); it != running_.end();) {
            const bool open = it->child.read_available();
            if (!it->is_truth) {
                for (const std::string& line : it->child.take_lines()) {
                    std::size_t index = 0;
                    RunStatus status = RunStatus::ok;
                    std::string failure;
                    if (parse_done_line(line, index, status)) {
                        it->reported.insert(index);
                        finished_run(index, status, "");
                    } else if (parse_host_failure_line(line, index, failure) && host_failure_.empty()) {
                        host_failure_ = run_label(plan_.runs[index]) + ": " + failure;
                    }
                }
            }
            if (open) {
                ++it;
                continue;
            }
            const ChildOutcome outcome = it->child.reap();
            if (it->is_truth)
                truth_finished(it->index, outcome);
            else
                cell_finished(*it, outcome);
            it = running_.erase(it);
        }
    }

    void truth_finished(std::size_t s, const ChildOutcome& outcome) {
        TruthState& state = truths_[s];
        const std::string name = plan_.scenarios[s].name;
        if (outcome.kind == ChildOutcome::Kind::exited && outcome.exit_code == kHostFailureExitCode) {
            std::string reason = outcome.output;
            if (reason.rfind(kHostFailurePrefix, 0) == 0) reason = reason.substr(kHostFailurePrefix.size());
            if (host_failure_.empty())
                host_failure_ = "the truth of scenario '" + name + "' could not be cached: " + reason;
            return;
        }
        if (outcome.succeeded()) {
            if (auto loaded = load_truth(state.cache_file)) {
                state.truth = std::move(*loaded);
                state.stage = TruthState::Stage::ready;
                progress_.note("truth of '" + name + "' " + outcome.output.substr(0, outcome.output.find('\n')));
                truth_ready(s);
                return;
            }
            if (host_failure_.empty())
                host_failure_ = "the simulated truth of scenario '" + name + "' could not be read back from " +
                                state.cache_file.string();
            return;
        } else {
            std::string reason = outcome.output;
            while (!reason.empty() && reason.back() == '\n') reason.pop_back();
            state.error = "simulating the truth of scenario '" + name + "' failed: " +
                          (outcome.kind == ChildOutcome::Kind::signaled ? "the simulation process " + outcome.describe()
                                                                       : reason);
        }
        state.stage = TruthState::Stage::failed;
        spdlog::error("{}", state.error);
    }

    // The truth window for plots, for scenarios with kept cells.
    void truth_ready(std::size_t s) {
        if (!kept_scenarios_.count(s)) return;
        const KeepRule& keep = plan_.matrix.keep;
        const double truth_rate = plan_.matrix.truth_rate_hz;
        const auto stride = static_cast<std::size_t>(std::max(1.0, std::ceil(truth_rate / 1000.0 - 1e-9)));
        write_truth_csv(run_folder::truth_window_file(dir_, plan_.scenarios[s].name),
                            slice_window(truths_[s].truth, {keep.window_begin_s, keep.window_end_s}, stride));
    }

    void cell_finished(const Running& r, const ChildOutcome& outcome) {
        // A worker stopped by a host failure (or a stop signal) leaves its unfinished runs
        // without a result, for --resume: they did not fail, the host did.
        if (outcome.kind == ChildOutcome::Kind::exited && outcome.exit_code == kHostFailureExitCode) {
            if (host_failure_.empty())
                host_failure_ = "a cell's worker process met a host failure: " + outcome.output;
            return;
        }
        if (g_stop_signal != 0) return;
        // Runs the worker did not report: their result file may exist (the report line was
        // lost), otherwise the worker itself died and they are recorded as crashed.
        for (std::size_t index : pending_by_cell_[r.index]) {
            if (r.reported.count(index)) continue;
            const PlannedRun& run = plan_.runs[index];
            std::optional<std::vector<RunRow>> existing;
            try {
                existing = read_run_result(dir_, run);
            } catch (const RunFolderError&) {
            }
            if (existing) {
                finished_run(index, existing->front().status, existing->front().message);
                continue;
            }
            const std::string message = "the cell's worker process " + outcome.describe() +
                                        " before this run finished";
            write_run_result(dir_, run, failure_rows(run, RunStatus::crashed, message));
            finished_run(index, RunStatus::crashed, message);
        }
        progress_.cell_finished();
    }

    void finished_run(std::size_t index, RunStatus status, std::string message) {
        ++executed_;
        const PlannedRun& run = plan_.runs[index];
        if (status != RunStatus::ok && message.empty()) {
            try {
                if (auto rows = read_run_result(dir_, run)) message = rows->front().message;
            } catch (const RunFolderError& e) {
                message = e.what();
            }
        }
        progress_.run_finished(status, run_label(run), message);
    }

    const MatrixPlan& plan_;
    fs::path dir_;
    std::size_t jobs_;
    ProgressReporter& progress_;
    std::map<std::size_t, std::vector<std::size_t>> pending_by_cell_;
    std::set<std::size_t> kept_scenarios_;
    std::vector<TruthState> truths_;
    std::vector<std::size_t> truth_queue_;
    std::vector<std::size_t> cell_queue_;
    std::list<Running> running_;
    std::vector<int> inherited_fds_;
    std::size_t executed_ = 0;
    std::string host_failure_;  // the first host failure met; then nothing more starts
};

Provenance make_provenance(const MatrixRunOptions& options, const MatrixPlan& plan,
                           const BuildAndHost& facts, std::size_t jobs) {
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
    p.matrix_file = plan.matrix.file.string();
    p.matrix_sha256 = plan.matrix.sha256;
    p.shard = options.shard.text();
    p.jobs = jobs;
    p.truth_rate_hz = plan.matrix.truth_rate_hz;
    std::set<std::string> seen;
    for (const ResolvedConfiguration& c : plan.configurations) {
        if (!c.library || !seen.insert(c.plugin_id).second) continue;
        const PluginInfo& info = c.library->info();
        std::string hash = info.sha256;  // from the scan: the bytes that were loaded
        if (hash.empty()) {
            try {
                hash = sha256_file_hex(info.file);
            } catch (const HashError& e) {
                hash = std::string("unknown: ") + e.what();
            }
        }
        p.plugins.push_back({info.id, info.version, info.file.string(), hash});
    }
    for (const Scenario& s : plan.scenarios)
        p.scenarios.push_back({s.name, s.file.string(), s.content_hash, s.realism.allow_unrealistic});
    for (const MetricColumn& c : metric_columns())
        if (c.host_dependent) p.host_dependent_columns.emplace_back(c.name);
    p.clock_overhead_ns = steady_clock_overhead_ns();
    return p;
}

}  // namespace

namespace {

// Whether a result found on disk is kept on resume; otherwise the reason to run it again.
std::string reason_to_run_again(const MatrixRunOptions& options, const fs::path& dir,
                                const PlannedRun& run, const std::vector<RunRow>& rows) {
    const RunStatus status = rows.front().status;
    if (options.retry_failed && (status == RunStatus::crashed || status == RunStatus::timeout))
        return "its recorded status is " + std::string(run_status_name(status)) + " (--retry-failed)";
    if (run.keep_estimates && status == RunStatus::ok) return kept_estimates_problem(dir, run);
    return "";
}

MatrixRunSummary run_matrix_in_folder(const MatrixRunOptions& options, const MatrixPlan& plan,
                                      const BuildAndHost& facts, MatrixRunSummary& summary,
                                      const fs::path& cache_dir, std::size_t jobs,
                                      std::chrono::steady_clock::time_point start) {
    const fs::path& dir = summary.output_dir;
    const Matrix& matrix = plan.matrix;
    const FolderLock lock(dir);
    prepare_folder(options, plan, dir, cache_dir, plan_csv_text(plan.runs), run_settings_text(plan));

    // This shard's runs, those already done, and what the rest needs. A result file that is
    // damaged (it does not match its end record), or whose kept estimates are, is run again.
    std::vector<bool> expected(plan.runs.size(), false);
    std::map<std::size_t, std::vector<std::size_t>> pending_by_cell;
    std::set<std::size_t> scenarios_with_work, kept_scenarios;
    for (const PlannedRun& run : plan.runs) {
        if (!options.shard.contains_cell(run.cell)) continue;
        expected[run.index] = true;
        ++summary.runs_in_shard;
        const std::size_t scenario = plan.cell_of(run).scenario;
        if (run.keep_estimates) kept_scenarios.insert(scenario);
        std::optional<std::vector<RunRow>> existing;
        try {
            existing = read_run_result(dir, run);
        } catch (const RunFolderError& e) {
            spdlog::warn("{}; running it again", e.what());
            fs::remove(run_folder::run_result_file(dir, run.run_id));
            ++summary.runs_damaged;
        }
        if (existing) {
            const std::string again = reason_to_run_again(options, dir, run, *existing);
            if (again.empty()) {
                ++summary.runs_already_done;
                continue;
            }
            spdlog::warn("{}: {}; running it again", run_folder::run_result_file(dir, run.run_id).string(), again);
            fs::remove(run_folder::run_result_file(dir, run.run_id));
        }
        pending_by_cell[run.cell].push_back(run.index);
        scenarios_with_work.insert(scenario);
    }
    std::set<std::size_t> truths_needed = scenarios_with_work;
    for (std::size_t s : kept_scenarios)
        if (!fs::exists(run_folder::truth_window_file(dir, plan.scenarios[s].name)))
            truths_needed.insert(s);

    const std::size_t pending = summary.runs_in_shard - summary.runs_already_done;
    std::size_t cells_in_shard = 0;
    for (std::size_t c = 0; c < plan.cells.size(); ++c) cells_in_shard += options.shard.contains_cell(c) ? 1 : 0;
    spdlog::info("matrix '{}': {} runs in {} cells{}; {} to run with {} worker process{}{}",
                 matrix.name, summary.runs_in_shard,
                 cells_in_shard,
                 options.shard.is_whole() ? "" : " (shard " + options.shard.text() + ")", pending,
                 jobs, jobs == 1 ? "" : "es",
                 summary.runs_already_done > 0
                     ? " (" + std::to_string(summary.runs_already_done) + " already done)"
                     : "");

    ProgressReporter progress(pending, pending_by_cell.size(), options.progress_bar);
    {
        Scheduler scheduler(plan, dir, cache_dir, jobs, progress, pending_by_cell, kept_scenarios);
        scheduler.close_in_workers(lock.fd());
        try {
            scheduler.request_truths(truths_needed);
            scheduler.run();
        } catch (...) {
            summary.runs_executed = scheduler.executed();
            progress.finish();
            remove_leftovers(dir, cache_dir);
            throw;
        }
        summary.runs_executed = scheduler.executed();
    }
    progress.finish();
    remove_leftovers(dir, cache_dir);

    summary.aggregation = aggregate_results(plan.runs, expected, {dir}, dir);
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Provenance provenance = make_provenance(options, plan, facts, jobs);
    provenance.runs_planned = summary.aggregation.expected;
    provenance.runs_missing = summary.aggregation.missing();
    provenance.runs_by_status = summary.aggregation.by_status;
    provenance.wall_time_s = summary.wall_time_s;
    write_provenance_json(run_folder::provenance_json(dir), provenance);
    remove_leftovers(dir, cache_dir);
    return summary;
}

}  // namespace

MatrixRunSummary run_matrix(const MatrixRunOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const BuildAndHost facts = build_and_host();
    Matrix matrix = load_matrix(options.matrix_file);
    if (options.memory_limit_mib) matrix.memory_limit_mib = *options.memory_limit_mib;
    if (options.cpu_time_limit_s) matrix.cpu_time_limit_s = *options.cpu_time_limit_s;
    const auto folders = plugin_search_path(options.plugin_folders);
    const PluginCatalog catalog = PluginCatalog::discover(folders, options.catalog);
    for (const auto& refused : catalog.refused())
        spdlog::warn("plugin file refused: {}: {}", refused.file.string(), refused.reason);
    const MatrixPlan plan = make_plan(matrix, catalog, folders);
    for (const std::string& note : plan.notes) spdlog::info("{}", note);

    MatrixRunSummary summary;
    // Absolute before any plugin runs: a plugin that calls chdir() cannot move the results.
    summary.output_dir = fs::absolute(options.output_dir.empty() ? fs::path("results") / matrix.name
                                                                 : options.output_dir);
    const fs::path& dir = summary.output_dir;
    const fs::path cache_dir = fs::absolute(options.cache_dir.empty() ? run_folder::default_cache_dir(dir)
                                                                      : options.cache_dir);
    const std::size_t jobs = options.jobs > 0 ? options.jobs
                                              : std::max<std::size_t>(1, std::thread::hardware_concurrency());
    const StopSignals stop_signals;
    // Writing the folder and the cache, and starting workers, fail only because of the host:
    // such a failure is no run's result; it stops the run, which --resume then finishes.
    try {
        if (options.truth_only) {
            std::set<std::size_t> scenarios;
            for (const PlannedRun& run : plan.runs)
                if (options.shard.contains_cell(run.cell)) scenarios.insert(plan.cell_of(run).scenario);
            ProgressReporter progress(0, 0, options.progress_bar);
            Scheduler scheduler(plan, dir, cache_dir, jobs, progress, {}, {});
            scheduler.request_truths(scenarios);
            scheduler.run();
            progress.finish();
            remove_temporary_files(cache_dir, TemporaryFileOwners::dead_on_this_host);
            summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            return summary;
        }
        return run_matrix_in_folder(options, plan, facts, summary, cache_dir, jobs, start);
    } catch (const RunInterrupted& e) {
        const std::size_t done = summary.runs_already_done + summary.runs_executed;
        throw RunInterrupted(
            e.signal, std::string("stopped by ") + (e.signal == SIGINT ? "SIGINT" : "SIGTERM") + ": " +
                          std::to_string(done) + " of the " + std::to_string(summary.runs_in_shard) +
                          " runs of this shard have a result in " + dir.string() + " (" +
                          std::to_string(summary.runs_executed) + " of them from this session); "
                          "the other runs start again with: " + resume_command(options, dir));
    } catch (const HostError& e) {
        throw HostError(std::string("host failure, the run stopped: ") + e.what() +
                        ". No run was recorded as failed because of it; once the cause is fixed "
                        "(e.g. space freed), finish with: " + resume_command(options, dir));
    } catch (const ReportWriteError& e) {
        throw HostError(std::string("host failure, the run stopped: ") + e.what() +
                        ". Once the cause is fixed (e.g. space freed), finish with: " +
                        resume_command(options, dir));
    } catch (const fs::filesystem_error& e) {
        throw HostError(std::string("host failure, the run stopped: ") + e.what() +
                        ". Once the cause is fixed, finish with: " + resume_command(options, dir));
    } catch (const std::system_error& e) {
        throw HostError(std::string("host failure, the run stopped (cannot create a worker "
                                    "process?): ") + e.what() +
                        ". Once the cause is fixed, finish with: " + resume_command(options, dir));
    }
}

}  // namespace estbench

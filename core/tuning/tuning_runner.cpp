#include "tuning/tuning_runner.hpp"

#include "matrix/matrix_file.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "report/atomic_file.hpp"
#include "report/number_text.hpp"
#include "report/tuned_leaderboard_csv.hpp"
#include "report/tuning_history_csv.hpp"
#include "results/run_folder.hpp"
#include "results/run_folder_reader.hpp"
#include "runner/cell_worker.hpp"
#include "runner/child_process.hpp"
#include "runner/folder_lock.hpp"
#include "runner/matrix_plan.hpp"
#include "runner/matrix_runner.hpp"
#include "runner/run_execution.hpp"
#include "runner/truth_cache.hpp"
#include "tuning/tuned_leaderboard.hpp"
#include "tuning/tuning_job.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <list>
#include <optional>
#include <tuple>
#include <thread>

#include <poll.h>

namespace estbench {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Loads every scenario's truth from the cache, simulating (in child processes, `jobs` at a
// time) those that are missing. Throws RunnerError when a simulation fails.
std::vector<KinematicSeries> truths_for(const MatrixPlan& plan, const fs::path& cache_dir, std::size_t jobs,
                                        const std::vector<int>& close_in_child) {
    const std::size_t n = plan.scenarios.size();
    std::vector<KinematicSeries> truths(n);
    std::vector<fs::path> files(n);
    std::vector<std::size_t> missing;
    for (std::size_t s = 0; s < n; ++s) {
        files[s] = truth_cache_file(cache_dir, plan.scenarios[s].content_hash, plan.matrix.truth_rate_hz);
        if (auto cached = load_truth(files[s])) truths[s] = std::move(*cached);
        else missing.push_back(s);
    }
    for (std::size_t begin = 0; begin < missing.size(); begin += jobs) {
        std::vector<std::pair<std::size_t, ChildProcess>> running;
        for (std::size_t i = begin; i < std::min(missing.size(), begin + jobs); ++i) {
            const std::size_t s = missing[i];
            const Scenario& scenario = plan.scenarios[s];
            const double rate = plan.matrix.truth_rate_hz;
            const fs::path file = files[s];
            spdlog::info("simulating the truth of '{}' at {} Hz", scenario.name, number_text(rate));
            running.emplace_back(s, ChildProcess::start(
                                        [&scenario, rate, file](int fd) {
                                            try {
                                                const SimulationResult result = simulate_scenario(scenario, rate);
                                                fs::create_directories(file.parent_path());
                                                save_truth(file, result.truth);
                                                return 0;
                                            } catch (const std::exception& e) {
                                                write_all(fd, e.what());
                                                return 1;
                                            }
                                        },
                                        close_in_child));
        }
        for (auto& [s, child] : running) {
            const ChildOutcome outcome = child.wait(std::nullopt);
            auto loaded = outcome.succeeded() ? load_truth(files[s]) : std::nullopt;
            if (!loaded)
                throw RunnerError("simulating the truth of scenario '" + plan.scenarios[s].name +
                                  "' failed: " + (outcome.output.empty() ? outcome.describe() : outcome.output));
            truths[s] = std::move(*loaded);
        }
    }
    return truths;
}

// A job's worker process and what the parent has received from its attempts.
struct JobState {
    JobOutcome outcome;
    std::vector<Measurement> measurements;  // replayed into a restarted worker
    std::optional<ReportLine> in_progress;  // B or H without its M or h
    std::size_t attempts_without_progress = 0;
    std::size_t measurements_made = 0;
    Clock::time_point start, last_line;
};

class JobScheduler {
public:
    JobScheduler(const TuningContext& context, std::vector<JobState>& states, std::size_t jobs,
                 std::vector<int> close_in_child)
        : context_(context), states_(states), jobs_(jobs), close_(std::move(close_in_child)) {
        for (std::size_t i = 0; i < states_.size(); ++i) queue_.push_back(i);
    }

    void run() {
        while (!queue_.empty() || !running_.empty()) {
            while (running_.size() < jobs_ && !queue_.empty()) {
                start(queue_.front());
                queue_.erase(queue_.begin());
            }
            std::vector<pollfd> fds;
            for (const Running& r : running_) fds.push_back({r.child.fd(), POLLIN, 0});
            ::poll(fds.data(), fds.size(), 200);
            for (auto it = running_.begin(); it != running_.end();) {
                JobState& state = states_[it->job];
                const bool open = it->child.read_available();
                for (const std::string& line : it->child.take_lines()) take(state, line);
                if (open && seconds_since(state.last_line) > timeout_s(state)) {
                    it->child.kill_now();
                    finish(*it, it->child.reap(), true);
                    it = running_.erase(it);
                    continue;
                }
                if (open) {
                    ++it;
                    continue;
                }
                finish(*it, it->child.reap(), false);
                it = running_.erase(it);
            }
        }
    }

private:
    struct Running {
        ChildProcess child;
        std::size_t job;
    };

    double timeout_s(const JobState& state) const {
        const double per_run = context_.matrix.timeout_s;
        if (state.in_progress && state.in_progress->kind == "H") return per_run;
        return per_run * static_cast<double>(context_.spec.training_seeds.size());
    }

    void start(std::size_t index) {
        JobState& state = states_[index];
        state.outcome.history.clear();
        state.outcome.chosen.clear();
        state.in_progress.reset();
        state.last_line = Clock::now();
        if (state.outcome.restarts == 0 && state.attempts_without_progress == 0) state.start = Clock::now();
        const TuningContext& context = context_;
        const TuningJob job = state.outcome.job;
        const std::vector<Measurement> replay = state.measurements;
        std::vector<int> close = close_;
        for (const Running& r : running_) close.push_back(r.child.fd());
        running_.push_back({ChildProcess::start(
                                [&context, job, replay](int fd) { return run_tuning_job(context, job, replay, fd); },
                                close),
                            index});
    }

    void take(JobState& state, const std::string& line) {
        state.last_line = Clock::now();
        const auto parsed = parse_report_line(line);
        if (!parsed) return;  // e.g. an exception's text, kept in the child's output
        if (parsed->kind == "B" || parsed->kind == "H") {
            state.in_progress = parsed;
        } else if (parsed->kind == "M") {
            if (parsed->measurement.index == state.measurements.size()) {
                state.measurements.push_back(parsed->measurement);
                ++state.measurements_made;
            }
            state.in_progress.reset();
            state.attempts_without_progress = 0;
        } else if (parsed->kind == "h") {
            state.in_progress.reset();
            state.attempts_without_progress = 0;
        } else if (parsed->kind == "R") {
            state.outcome.history.push_back(parsed->history);
        } else if (parsed->kind == "C") {
            state.outcome.chosen.push_back(parsed->chosen);
        } else if (parsed->kind == kJobDoneLine) {
            state.outcome.finished = true;
        }
    }

    std::string job_label(const JobState& state) const {
        const TuningJob& job = state.outcome.job;
        return context_.spec.plugins[job.plugin] + " at " + number_text(context_.matrix.rates_hz[job.rate]) +
               " Hz, sensor " + context_.matrix.sensors[job.sensor].name +
               (job.transferred.empty() ? "" : " (parameters from other cells)");
    }

    // A finished worker: done, or its in-progress step scored as failed and the job restarted.
    void finish(const Running& r, const ChildOutcome& outcome, bool timed_out) {
        JobState& state = states_[r.job];
        if (state.outcome.finished && outcome.succeeded()) {
            state.outcome.wall_time_s = seconds_since(state.start);
            if (state.outcome.job.transferred.empty())
                spdlog::info("tuned {} ({} measurements, {:.1f} s)", job_label(state), state.measurements.size(),
                             state.outcome.wall_time_s);
            else
                spdlog::info("scored {} ({:.1f} s)", job_label(state), state.outcome.wall_time_s);
            return;
        }
        state.outcome.finished = false;
        const std::string how = timed_out ? "was killed after limits.timeout_s without a report"
                                          : outcome.describe();
        std::string reason = outcome.output.substr(outcome.output.rfind('\n', outcome.output.size() - 2) + 1);
        const std::string message = "the tuning worker process " + how;
        if (state.in_progress && state.in_progress->kind == "B" &&
            state.in_progress->measurement.index == state.measurements.size()) {
            Measurement failed = state.in_progress->measurement;
            failed.value = {false, kFailedObjective, message + " during this evaluation"};
            state.measurements.push_back(failed);
            spdlog::warn("{}: an evaluation {}; scored as failed, the job goes on", job_label(state), how);
        } else if (state.in_progress && state.in_progress->kind == "H") {
            std::vector<ChosenConfiguration> chosen = state.outcome.chosen;
            for (const HeldOutRun& h : held_out_runs(context_, state.outcome.job, chosen))
                if (h.run.run_id == state.in_progress->run_id)
                    write_run_result(context_.tuning_dir, h.run,
                                     failure_rows(h.run, timed_out ? RunStatus::timeout : RunStatus::crashed,
                                                  message + " during this held-out run"));
            spdlog::warn("{}: a held-out run {}; recorded as failed, the job goes on", job_label(state), how);
        } else if (++state.attempts_without_progress >= 2) {
            state.outcome.failure = message + " twice without progress (" + one_line(reason) + ")";
            spdlog::error("{}: {}", job_label(state), state.outcome.failure);
            return;
        }
        ++state.outcome.restarts;
        queue_.insert(queue_.begin(), r.job);
    }

    const TuningContext& context_;
    std::vector<JobState>& states_;
    std::size_t jobs_;
    std::vector<int> close_;
    std::vector<std::size_t> queue_;
    std::list<Running> running_;
};

// The tuned_all choice of the search job for (rate, sensor, plugin), if it finished.
const ChosenConfiguration* tuned_all_choice(const std::vector<JobState>& states, std::size_t rate,
                                            std::size_t sensor, std::size_t plugin) {
    for (const JobState& state : states) {
        const TuningJob& job = state.outcome.job;
        if (job.rate != rate || job.sensor != sensor || job.plugin != plugin || !state.outcome.finished) continue;
        for (const ChosenConfiguration& c : state.outcome.chosen)
            if (c.objective == "all") return &c;
    }
    return nullptr;
}

// The transfer job of a cell: every other sensor's tuned_all choice at the cell's rate
// (lo_sensor), and the tuned_all choices at the next lower and next higher rate of the matrix
// where the cell's sensor applies (lo_rate: the tables a user between two rates reads).
TuningJob transfer_job(const TuningContext& context, const std::vector<JobState>& states, const TuningJob& cell) {
    const Matrix& matrix = context.matrix;
    TuningJob job{cell.rate, cell.sensor, cell.plugin, {}};
    const auto add = [&](std::size_t rate, std::size_t sensor, const std::string& name) {
        if (const ChosenConfiguration* c = tuned_all_choice(states, rate, sensor, cell.plugin)) {
            ChosenConfiguration t = *c;
            t.objective = name;
            job.transferred.push_back(std::move(t));
        }
    };
    if (context.spec.leave_one_sensor_out)
        for (std::size_t s = 0; s < matrix.sensors.size(); ++s)
            if (s != cell.sensor && matrix.sensors[s].applies_at(matrix.rates_hz[cell.rate]))
                add(cell.rate, s, std::string(kLeaveOneSensorOut) + ":" + matrix.sensors[s].name);
    if (context.spec.leave_one_rate_out) {
        const SensorModel& sensor = matrix.sensors[cell.sensor];
        const double rate = matrix.rates_hz[cell.rate];
        std::optional<std::size_t> below, above;
        for (std::size_t r = 0; r < matrix.rates_hz.size(); ++r) {
            const double other = matrix.rates_hz[r];
            if (r == cell.rate || other == rate || !sensor.applies_at(other)) continue;
            if (other < rate && (!below || other > matrix.rates_hz[*below])) below = r;
            if (other > rate && (!above || other < matrix.rates_hz[*above])) above = r;
        }
        for (const auto& r : {below, above})
            if (r) add(*r, cell.sensor, std::string(kLeaveOneRateOut) + ":" + number_text(matrix.rates_hz[*r]));
    }
    return job;
}

}  // namespace

TuneSummary run_tuning(const TuneOptions& options) {
    const auto start = Clock::now();
    const Matrix matrix = load_matrix(options.matrix_file);
    const TuningSpec spec = load_tuning_spec(matrix);
    const auto folders = plugin_search_path(options.plugin_folders);
    const PluginCatalog catalog = PluginCatalog::discover(folders);
    const MatrixPlan plan = make_plan(matrix, catalog, folders);

    std::vector<std::shared_ptr<const PluginLibrary>> libraries;
    std::vector<SearchSpace> spaces;
    for (const std::string& id : spec.plugins) {
        libraries.push_back(catalog.find(id));
        spaces.push_back(libraries.back() ? make_search_space(libraries.back()->info(), declared_ranges(*libraries.back()),
                                                            spec.override_for(id))
                                          : SearchSpace{id, {}, {}});
    }

    TuneSummary summary;
    summary.output_dir = options.output_dir.empty() ? fs::path("results") / matrix.name : options.output_dir;
    const fs::path& dir = summary.output_dir;
    const fs::path tuning_dir = dir / "tuning";
    const fs::path cache_dir = options.cache_dir.empty() ? run_folder::default_cache_dir(dir) : options.cache_dir;
    const std::size_t jobs = options.jobs > 0 ? options.jobs
                                              : std::max<std::size_t>(1, std::thread::hardware_concurrency());
    const FolderLock lock(dir);
    fs::create_directories(run_folder::runs_dir(tuning_dir));

    const std::vector<KinematicSeries> truths = truths_for(plan, cache_dir, jobs, {lock.fd()});
    summary.truth_wall_time_s = seconds_since(start);
    const TuningContext context{matrix, spec, plan.scenarios, truths, libraries, spaces, tuning_dir};

    // Jobs, the 10 kHz ones first (they take longest), then rate, sensor and plugin order.
    std::vector<JobState> states;
    std::vector<std::size_t> rate_order(matrix.rates_hz.size());
    for (std::size_t r = 0; r < rate_order.size(); ++r) rate_order[r] = r;
    std::stable_sort(rate_order.begin(), rate_order.end(),
                     [&](std::size_t a, std::size_t b) { return matrix.rates_hz[a] > matrix.rates_hz[b]; });
    std::vector<JobOutcome> outcomes;
    for (std::size_t r : rate_order)
        for (std::size_t s = 0; s < matrix.sensors.size(); ++s)
            for (std::size_t p = 0; p < spec.plugins.size(); ++p) {
                if (!matrix.sensors[s].applies_at(matrix.rates_hz[r])) continue;  // the sensor declares other rates
                JobState state;
                state.outcome.job = {r, s, p, {}};
                if (!libraries[p]) {
                    state.outcome.failure = plan.configurations.empty() ? "plugin not found"
                                                                        : "no plugin with id '" + spec.plugins[p] +
                                                                              "' was found (found: " + catalog.id_list() + ")";
                    outcomes.push_back(state.outcome);
                    continue;
                }
                states.push_back(std::move(state));
            }
    spdlog::info("tuning '{}': {} estimators x {} rates x {} sensors = {} jobs; training seeds {}, "
                 "held-out seeds {}; budget {} global + {} local evaluations per objective; {} worker process{}",
                 matrix.name, spec.plugins.size(), matrix.rates_hz.size(), matrix.sensors.size(),
                 states.size() + outcomes.size(), spec.training_seeds.size(), spec.held_out_seeds.size(),
                 spec.budget.global_evaluations, spec.budget.local_evaluations, jobs, jobs == 1 ? "" : "es");
    JobScheduler(context, states, jobs, {lock.fd()}).run();

    // Then the transfer jobs: each cell's held-out seeds scored with the tuned_all choices of
    // the other sensors at its rate and of its neighbouring rates (docs/tuning.md).
    std::vector<JobState> transfers;
    for (const JobState& state : states)
        if (state.outcome.finished) {
            TuningJob job = transfer_job(context, states, state.outcome.job);
            if (job.transferred.empty()) continue;
            JobState transfer;
            transfer.outcome.job = std::move(job);
            transfers.push_back(std::move(transfer));
        }
    if (!transfers.empty()) {
        spdlog::info("scoring {} cells x estimators with parameters tuned on other sensors and rates",
                     transfers.size());
        JobScheduler(context, transfers, jobs, {lock.fd()}).run();
    }

    for (std::vector<JobState>* group : {&states, &transfers})
        for (JobState& state : *group) {
            summary.measurements += state.measurements_made;
            for (const Measurement& m : state.measurements) summary.failed_measurements += m.value.ok ? 0 : 1;
            summary.restarts += state.outcome.restarts;
            outcomes.push_back(std::move(state.outcome));
        }
    // Job order: matrix order of rate, sensor, plugin (not the order they ran in), searches
    // before transfers.
    std::stable_sort(outcomes.begin(), outcomes.end(), [](const JobOutcome& a, const JobOutcome& b) {
        return std::make_tuple(a.job.rate, a.job.sensor, a.job.plugin, !a.job.transferred.empty()) <
               std::make_tuple(b.job.rate, b.job.sensor, b.job.plugin, !b.job.transferred.empty());
    });

    std::map<std::string, std::vector<RunRow>> rows_by_run_id;
    std::vector<HistoryCsvRow> history;
    for (const JobOutcome& outcome : outcomes) {
        summary.jobs += 1;
        if (!outcome.finished) {
            summary.jobs_failed += 1;
            continue;
        }
        for (const HeldOutRun& h : held_out_runs(context, outcome.job, outcome.chosen)) {
            const fs::path file = run_folder::run_result_file(tuning_dir, h.run.run_id);
            if (!fs::exists(file)) continue;
            rows_by_run_id[h.run.run_id] = read_run_rows(file);
            summary.held_out_runs += 1;
        }
        if (outcome.job.transferred.empty())
            for (const ChosenConfiguration& c : outcome.chosen) summary.choices_at_bound += c.at_bound.empty() ? 0 : 1;
        for (const HistoryRecord& r : outcome.history)
            history.push_back({matrix.rates_hz[outcome.job.rate], matrix.sensors[outcome.job.sensor].name,
                               spec.plugins[outcome.job.plugin], r.objective, r.phase, r.evaluation, r.params,
                               r.value, r.per_scenario, r.note});
    }
    const std::vector<TunedEntry> board = compute_tuned_leaderboard(context, outcomes, rows_by_run_id);
    write_tuning_history_csv(tuning_dir / "history.csv", history);
    write_tuned_leaderboard_csv(dir / "tuned_leaderboard.csv", board);
    write_robustness_csv(dir / "robustness.csv", compute_robustness(board));
    summary.wall_time_s = seconds_since(start);
    return summary;
}

}  // namespace estbench

#include "runner/cell_worker.hpp"

#include "report/atomic_file.hpp"
#include "report/number_text.hpp"
#include "report/runs_csv.hpp"
#include "results/end_record.hpp"
#include "results/run_folder.hpp"
#include "runner/child_process.hpp"
#include "runner/host_failure.hpp"
#include "runner/run_execution.hpp"
#include "sensor/sensor_model.hpp"

#include <charconv>
#include <cmath>
#include <chrono>
#include <optional>
#include <sstream>
#include <system_error>

namespace estbench {

namespace {

constexpr const char* kStatusPrefix = "STATUS ";

// What the run's own child process does: execute, then send "STATUS <s>\n" + the rows' CSV.
// A kept-estimates file that cannot be written is the host's failure, not the run's result.
int run_in_child(const RunInputs& inputs, int fd) {
    std::vector<RunRow> rows;
    try {
        rows = execute_run(inputs);
    } catch (const ReportWriteError& e) {
        write_all(fd, std::string(kHostFailurePrefix) + e.what());
        return kHostFailureExitCode;
    } catch (const std::filesystem::filesystem_error& e) {
        write_all(fd, std::string(kHostFailurePrefix) + e.what());
        return kHostFailureExitCode;
    }
    const RunStatus status = rows.empty() ? RunStatus::error : rows.front().status;
    const std::string message =
        std::string(kStatusPrefix) + std::string(run_status_name(status)) + "\n" + run_result_text(rows);
    return write_all(fd, message) ? 0 : 74;
}

// What a host failure reported by a worker says ("cannot write ...: No space left on device").
std::string host_failure_text(const ChildOutcome& outcome) {
    const auto at = outcome.output.find(kHostFailurePrefix);
    std::string text = at == std::string::npos ? "the run's worker process met a host failure"
                                               : outcome.output.substr(at + kHostFailurePrefix.size());
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
}

// Tells the runner that the cell stopped at a host failure; the cell's worker then exits.
int report_host_failure(int report_fd, std::size_t run_index, std::string text) {
    for (char& c : text)
        if (c == '\n') c = ' ';
    write_all(report_fd, std::string(kHostFailurePrefix) + std::to_string(run_index) + " " + text + "\n");
    return kHostFailureExitCode;
}

std::string seconds_text(double s) { return number_text(s) + " s"; }

// The run's rows from its child's outcome: the child's own rows when it finished, a status
// of the runner's making when it did not.
std::string mib_text(double bytes) { return number_text(std::round(bytes / (1024.0 * 1024.0))) + " MiB"; }

// A failed run that hit a resource limit gets that limit's status, with what was measured.
void apply_limit_status(const ChildOutcome& outcome, const ChildLimits& limits, RunStatus& status,
                        std::vector<RunRow>& rows, std::string& csv, const PlannedRun& run) {
    if (status == RunStatus::ok || status == RunStatus::timeout) return;
    std::string first_message = rows.empty() ? std::string() : rows.front().message;
    if (outcome.exceeded_cpu_time(limits)) {
        status = RunStatus::cpu_time_exceeded;
        rows = failure_rows(run, status, "used " + number_text(outcome.cpu_time_s) +
                                             " s of CPU time, more than limits.cpu_time_s = " +
                                             seconds_text(*limits.cpu_time_s) + "; the worker " +
                                             outcome.describe());
    } else if (outcome.reached_memory_limit(limits)) {
        if (first_message.empty() && !csv.empty())  // the run's own rows, from the child
            first_message = "the run failed with status " + std::string(run_status_name(status));
        status = RunStatus::out_of_memory;
        rows = failure_rows(run, status, "reached limits.memory_mib = " +
                                             mib_text(static_cast<double>(*limits.memory_bytes)) +
                                             " (peak resident " +
                                             mib_text(static_cast<double>(outcome.max_resident_bytes)) +
                                             "); then " + (first_message.empty() ? "the worker " + outcome.describe() : first_message));
    } else {
        return;
    }
    csv.clear();
}

std::vector<RunRow> rows_from_outcome(const PlannedRun& run, const ChildOutcome& outcome,
                                      double timeout_s, RunStatus& status, std::string& csv) {
    if (outcome.kind == ChildOutcome::Kind::timed_out) {
        status = RunStatus::timeout;
        return failure_rows(run, status,
                            "no result within limits.timeout_s = " + seconds_text(timeout_s) +
                                "; the worker process was killed");
    }
    const std::string& out = outcome.output;
    const auto newline = out.find('\n');
    if (outcome.succeeded() && out.rfind(kStatusPrefix, 0) == 0 && newline != std::string::npos) {
        const std::string name = out.substr(std::string(kStatusPrefix).size(),
                                            newline - std::string(kStatusPrefix).size());
        const std::string body = out.substr(newline + 1);
        if (auto parsed = parse_run_status(name);
            parsed && body.rfind(runs_csv_header() + "\n", 0) == 0 && check_end_record(body).ok()) {
            status = *parsed;
            csv = body;
            return {};
        }
    }
    status = RunStatus::crashed;
    std::string message = "the worker process " + outcome.describe() + " before it sent a result";
    if (const auto failed = out.find("child failed: "); failed != std::string::npos) {
        std::string reason = out.substr(failed + 14);
        while (!reason.empty() && reason.back() == '\n') reason.pop_back();
        message += " (" + reason + ")";
    }
    return failure_rows(run, status, message);
}

}  // namespace

std::string done_line(std::size_t run_index, RunStatus status) {
    return "done " + std::to_string(run_index) + " " + std::string(run_status_name(status)) + "\n";
}

bool parse_host_failure_line(const std::string& line, std::size_t& run_index, std::string& text) {
    if (line.rfind(kHostFailurePrefix, 0) != 0) return false;
    const std::string rest = line.substr(kHostFailurePrefix.size());
    const auto space = rest.find(' ');
    if (space == std::string::npos) return false;
    auto [ptr, error] = std::from_chars(rest.data(), rest.data() + space, run_index);
    if (error != std::errc() || ptr != rest.data() + space) return false;
    text = rest.substr(space + 1);
    return true;
}

bool parse_done_line(const std::string& line, std::size_t& run_index, RunStatus& status) {
    std::istringstream in(line);
    std::string word, index_text, status_text;
    if (!(in >> word >> index_text >> status_text) || word != "done") return false;
    auto [ptr, error] = std::from_chars(index_text.data(), index_text.data() + index_text.size(), run_index);
    if (error != std::errc() || ptr != index_text.data() + index_text.size()) return false;
    const auto parsed = parse_run_status(status_text);
    if (!parsed) return false;
    status = *parsed;
    return true;
}

void write_run_result(const std::filesystem::path& output_dir, const PlannedRun& run,
                      const std::vector<RunRow>& rows) {
    write_file_atomically(run_folder::run_result_file(output_dir, run.run_id), run_result_text(rows));
}

ChildLimits run_worker_limits(const Matrix& matrix) {
    ChildLimits limits;
    limits.memory_bytes = static_cast<std::uint64_t>(matrix.memory_limit_mib * 1024.0 * 1024.0);
    limits.cpu_time_s = matrix.cpu_time_limit_s;
    return limits;
}

int run_cell(const CellJob& job, int report_fd) {
    const MatrixPlan& plan = job.plan;
    const CellKey& cell = plan.cells[job.cell];
    const SensorModel& sensor = plan.matrix.sensors[cell.sensor];
    const double rate_hz = plan.matrix.rates_hz[cell.rate];
    const std::uint64_t seed = plan.matrix.seeds[cell.seed];

    PositionLog log;
    std::string measure_error;
    try {
        log = measure(job.truth, sensor, rate_hz, seed);
    } catch (const std::exception& e) {
        measure_error = std::string("measuring the cell's log failed: ") + e.what();
    }

    const KeepRule& keep = plan.matrix.keep;
    const TimeWindow window{keep.window_begin_s, keep.window_end_s};
    const double timeout_s = plan.matrix.timeout_s;
    const ChildLimits limits = run_worker_limits(plan.matrix);
    for (std::size_t index : job.runs) {
        const PlannedRun& run = plan.runs[index];
        const ResolvedConfiguration& configuration = plan.configuration_of(run);
        RunStatus status = RunStatus::error;
        std::vector<RunRow> rows;
        std::string csv;
        if (!measure_error.empty()) {
            rows = failure_rows(run, status, measure_error);
        } else if (!configuration.library) {
            status = RunStatus::failed_to_load;
            rows = failure_rows(run, status, configuration.load_error);
        } else {
            const RunInputs inputs{run,    configuration,    job.truth, log,
                                   sensor, plan.matrix.scoring, window, job.output_dir,
                                   job.scoring_truth};
            const auto deadline = std::chrono::steady_clock::now() +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(timeout_s));
            std::optional<ChildProcess> child;
            try {
                child = ChildProcess::start([&inputs](int fd) { return run_in_child(inputs, fd); },
                                            {report_fd}, limits);
            } catch (const std::system_error& e) {
                return report_host_failure(report_fd, index,
                                           std::string("cannot create the run's worker process: ") + e.what());
            }
            const ChildOutcome outcome = child->wait(deadline);
            if (outcome.kind == ChildOutcome::Kind::exited && outcome.exit_code == kHostFailureExitCode)
                return report_host_failure(report_fd, index, host_failure_text(outcome));
            rows = rows_from_outcome(run, outcome, timeout_s, status, csv);
            apply_limit_status(outcome, limits, status, rows, csv, run);
        }
        if (csv.empty()) csv = run_result_text(rows);
        try {
            write_file_atomically(run_folder::run_result_file(job.output_dir, run.run_id), csv);
        } catch (const ReportWriteError& e) {
            return report_host_failure(report_fd, index, e.what());
        }
        if (!write_all(report_fd, done_line(index, status))) return 75;
    }
    return 0;
}

}  // namespace estbench

#include "results/run_folder_reader.hpp"

#include "input/csv_rows.hpp"
#include "input/log_read_error.hpp"
#include "results/end_record.hpp"
#include "results/run_folder.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

namespace estbench {

namespace {

[[noreturn]] void fail_at(const CsvRows& rows, std::size_t column, const std::string& name,
                          const std::string& problem) {
    try {
        rows.fail(column, name, problem);
    } catch (const LogReadError& e) {
        throw RunFolderError(e.what());
    }
}

std::vector<std::string_view> expect_header(CsvRows& rows, const std::vector<std::string>& names) {
    std::vector<std::string_view> fields;
    bool any = false;
    try {
        any = rows.next(fields);
    } catch (const LogReadError& e) {
        throw RunFolderError(e.what());
    }
    if (!any) fail_at(rows, 0, "", "the file is empty; expected a header line");
    if (fields.size() != names.size())
        fail_at(rows, 0, "", "expected " + std::to_string(names.size()) + " columns, found " +
                                 std::to_string(fields.size()));
    for (std::size_t c = 0; c < names.size(); ++c)
        if (fields[c] != names[c])
            fail_at(rows, c + 1, std::string(fields[c]), "expected the column '" + names[c] + "'");
    return fields;
}

bool next_row(CsvRows& rows, std::vector<std::string_view>& fields, std::size_t columns) {
    bool any = false;
    try {
        any = rows.next(fields);
    } catch (const LogReadError& e) {
        throw RunFolderError(e.what());
    }
    if (any && !fields.empty() && fields[0].substr(0, 4) == "#end") return false;  // end record
    if (any && fields.size() != columns)
        fail_at(rows, 0, "", "expected " + std::to_string(columns) + " fields, found " +
                                 std::to_string(fields.size()));
    return any;
}

double number_field(const CsvRows& rows, std::size_t column, const std::string& name,
                    std::string_view text, bool empty_is_nan) {
    if (text.empty() && empty_is_nan) return std::numeric_limits<double>::quiet_NaN();
    double value = 0.0;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || ptr != text.data() + text.size())
        fail_at(rows, column, name, "expected a number, found '" + std::string(text) + "'");
    return value;
}

template <class Unsigned>
Unsigned unsigned_field(const CsvRows& rows, std::size_t column, const std::string& name,
                        std::string_view text) {
    Unsigned value = 0;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || ptr != text.data() + text.size())
        fail_at(rows, column, name, "expected a whole number, found '" + std::string(text) + "'");
    return value;
}

bool flag_field(const CsvRows& rows, std::size_t column, const std::string& name,
                std::string_view text) {
    if (text == "true") return true;
    if (text == "false") return false;
    fail_at(rows, column, name, "expected true or false, found '" + std::string(text) + "'");
}

std::vector<std::string> plan_header() {
    return std::vector<std::string>(std::begin(kPlanColumns), std::end(kPlanColumns));
}

std::vector<std::string> runs_header() {
    std::vector<std::string> names(kRunIdentityColumns.begin(), kRunIdentityColumns.end());
    for (const MetricColumn& c : metric_columns()) names.emplace_back(c.name);
    return names;
}

}  // namespace

std::vector<PlannedRun> read_plan(const std::filesystem::path& file) {
    std::vector<PlannedRun> plan;
    try {
        CsvRows rows(file);
        const auto names = plan_header();
        expect_header(rows, names);
        std::vector<std::string_view> f;
        while (next_row(rows, f, names.size())) {
            PlannedRun run;
            run.index = unsigned_field<std::size_t>(rows, 1, names[0], f[0]);
            run.run_id = std::string(f[1]);
            run.cell = unsigned_field<std::size_t>(rows, 3, names[2], f[2]);
            run.estimator = std::string(f[3]);
            run.plugin_version = std::string(f[4]);
            run.params = std::string(f[5]);
            run.causal = flag_field(rows, 7, names[6], f[6]);
            run.scenario = std::string(f[7]);
            run.rate_hz = number_field(rows, 9, names[8], f[8], false);
            run.sensor = std::string(f[9]);
            run.seed = unsigned_field<std::uint64_t>(rows, 11, names[10], f[10]);
            run.joint_count = unsigned_field<std::size_t>(rows, 12, names[11], f[11]);
            run.keep_estimates = flag_field(rows, 13, names[12], f[12]);
            if (run.index != plan.size())
                fail_at(rows, 1, names[0], "expected index " + std::to_string(plan.size()));
            plan.push_back(std::move(run));
        }
    } catch (const LogReadError& e) {
        throw RunFolderError(e.what());
    }
    return plan;
}

std::vector<RunRow> read_run_rows(const std::filesystem::path& file) {
    std::vector<RunRow> result;
    try {
        CsvRows rows(file);
        const auto names = runs_header();
        expect_header(rows, names);
        const auto& metrics = metric_columns();
        std::vector<std::string_view> f;
        while (next_row(rows, f, names.size())) {
            RunRow row;
            row.estimator = std::string(f[0]);
            row.params = std::string(f[1]);
            row.scenario = std::string(f[2]);
            row.rate_hz = number_field(rows, 4, names[3], f[3], false);
            row.sensor = std::string(f[4]);
            row.seed = unsigned_field<std::uint64_t>(rows, 6, names[5], f[5]);
            row.joint = unsigned_field<std::size_t>(rows, 7, names[6], f[6]);
            const auto status = parse_run_status(f[7]);
            if (!status)
                fail_at(rows, 8, names[7], "expected a status (ok, crashed, timeout, error, "
                                           "invalid_output, failed_to_load, out_of_memory, "
                                           "cpu_time_exceeded), found '" +
                                               std::string(f[7]) + "'");
            row.status = *status;
            row.message = std::string(f[8]);
            for (std::size_t c = 0; c < metrics.size(); ++c) {
                const std::size_t column = kRunIdentityColumns.size() + c;
                metrics[c].set(row, number_field(rows, column + 1, names[column], f[column], true));
            }
            result.push_back(std::move(row));
        }
    } catch (const LogReadError& e) {
        throw RunFolderError(e.what());
    }
    return result;
}

std::optional<std::vector<RunRow>> read_run_result(const std::filesystem::path& dir,
                                                   const PlannedRun& run) {
    const auto file = run_folder::run_result_file(dir, run.run_id);
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) return std::nullopt;
    const EndRecordCheck whole = check_end_record_file(file);
    if (!whole.ok()) throw RunFolderError(file.string() + ": damaged result file: " + whole.problem);
    std::vector<RunRow> rows = read_run_rows(file);
    if (rows.empty()) throw RunFolderError(file.string() + ": no rows; expected one per joint");
    if (rows.size() != whole.rows)
        throw RunFolderError(file.string() + ": damaged result file: " + std::to_string(rows.size()) +
                             " rows, but its end record says " + std::to_string(whole.rows));
    for (const RunRow& row : rows)
        if (row.estimator != run.estimator || row.params != run.params ||
            row.scenario != run.scenario || row.rate_hz != run.rate_hz ||
            row.sensor != run.sensor || row.seed != run.seed)
            throw RunFolderError(file.string() + ": its rows belong to another run than " +
                                 run.run_id + " of plan.csv");
    return rows;
}

std::string kept_estimates_problem(const std::filesystem::path& dir, const PlannedRun& run) {
    const auto file = run_folder::estimates_dir(dir) / run_folder::kept_estimates_name(run.run_id);
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) return file.string() + ": missing";
    const EndRecordCheck whole = check_end_record_file(file);
    return whole.ok() ? std::string() : file.string() + ": damaged kept-estimates file: " + whole.problem;
}

}  // namespace estbench

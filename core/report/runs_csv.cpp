#include "report/runs_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/csv_text.hpp"
#include "report/number_text.hpp"
#include "results/end_record.hpp"

namespace estbench {

std::string runs_csv_header() {
    std::string header;
    for (const char* name : kRunIdentityColumns) header += std::string(header.empty() ? "" : ",") + name;
    for (const MetricColumn& column : metric_columns()) header += std::string(",") + column.name;
    return header;
}

std::string runs_csv_text(const std::vector<RunRow>& rows) {
    std::string text = runs_csv_header() + "\n";
    for (const RunRow& row : rows) {
        append_csv_text(text, row.estimator);
        text += ',';
        append_csv_text(text, row.params);
        text += ',';
        append_csv_text(text, row.scenario);
        text += ',';
        append_number(text, row.rate_hz);
        text += ',';
        append_csv_text(text, row.sensor);
        text += ',' + std::to_string(row.seed) + ',' + std::to_string(row.joint) + ',';
        text += run_status_name(row.status);
        text += ',';
        append_csv_text(text, row.message);
        for (const MetricColumn& column : metric_columns()) {
            text += ',';
            append_csv_number(text, column.get(row));
        }
        text += '\n';
    }
    return text;
}

std::string run_result_text(const std::vector<RunRow>& rows) {
    return with_end_record(runs_csv_text(rows), rows.size());
}

void write_runs_csv(const std::filesystem::path& file, const std::vector<RunRow>& rows) {
    write_file_atomically(file, runs_csv_text(rows));
}

}  // namespace estbench

#include "report/tuning_history_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/csv_text.hpp"

namespace estbench {

std::string tuning_history_csv_header() {
    return "rate_hz,sensor,estimator,objective,phase,evaluation,params,objective_value,per_scenario,note";
}

std::string tuning_history_csv_text(const std::vector<HistoryCsvRow>& rows) {
    std::string out = tuning_history_csv_header() + "\n";
    for (const HistoryCsvRow& r : rows) {
        append_csv_number(out, r.rate_hz);
        for (const std::string* t : {&r.sensor, &r.estimator, &r.objective, &r.phase}) {
            out += ',';
            append_csv_text(out, *t);
        }
        out += ',' + std::to_string(r.evaluation) + ',';
        append_csv_text(out, r.params);
        out += ',';
        append_csv_number(out, r.value);
        out += ',';
        append_csv_text(out, r.per_scenario);
        out += ',';
        append_csv_text(out, r.note);
        out += '\n';
    }
    return out;
}

void write_tuning_history_csv(const std::filesystem::path& file, const std::vector<HistoryCsvRow>& rows) {
    write_file_atomically(file, tuning_history_csv_text(rows));
}

}  // namespace estbench

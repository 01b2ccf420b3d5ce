// tuning/history.csv: every evaluation of every search (job, objective, phase, the parameters
// in full, the objective and each training scenario's value, why a measurement failed), and
// tuning/chosen.csv: the configuration each search chose. Fixed columns, in job order.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

struct HistoryCsvRow {
    double rate_hz = 0.0;
    std::string sensor, estimator, objective, phase;
    std::size_t evaluation = 0;
    std::string params;
    double value = 0.0;
    std::string per_scenario, note;
};

std::string tuning_history_csv_header();
std::string tuning_history_csv_text(const std::vector<HistoryCsvRow>& rows);
void write_tuning_history_csv(const std::filesystem::path& file, const std::vector<HistoryCsvRow>& rows);

}  // namespace estbench

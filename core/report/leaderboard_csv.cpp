#include "report/leaderboard_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/csv_text.hpp"
#include "report/number_text.hpp"

#include <stdexcept>

namespace estbench {

namespace {

enum class Statistic { mean, ci95 };

struct StatisticColumn {
    const char* metric;  // a metric_columns() name
    Statistic statistic;
};

// The schema's required columns first, then the extras, in this order.
const std::vector<StatisticColumn>& statistic_columns_before_timing() {
    static const std::vector<StatisticColumn> columns{
        {"vel_rmse", Statistic::mean},          {"vel_rmse", Statistic::ci95},
        {"acc_rmse", Statistic::mean},          {"acc_rmse", Statistic::ci95},
        {"vel_nrmse", Statistic::mean},         {"acc_nrmse", Statistic::mean},
        {"vel_delay_s", Statistic::mean},       {"acc_delay_s", Statistic::mean},
        {"vel_jitter", Statistic::mean},        {"acc_jitter", Statistic::mean},
        {"vel_within_3sigma", Statistic::mean}, {"acc_within_3sigma", Statistic::mean}};
    return columns;
}

const std::vector<StatisticColumn>& statistic_columns_after_timing() {
    static const std::vector<StatisticColumn> columns{
        {"vel_nrmse", Statistic::ci95},   {"acc_nrmse", Statistic::ci95},
        {"vel_delay_s", Statistic::ci95}, {"acc_delay_s", Statistic::ci95},
        {"vel_jitter", Statistic::ci95},  {"acc_jitter", Statistic::ci95},
        {"vel_max_abs", Statistic::mean}, {"acc_max_abs", Statistic::mean},
        {"vel_nees", Statistic::mean},    {"acc_nees", Statistic::mean}};
    return columns;
}

// The still-period metric (docs/metrics.md), after the columns readers already know.
const std::vector<StatisticColumn>& still_period_columns() {
    static const std::vector<StatisticColumn> columns{{"vel_rest_rmse", Statistic::mean},
                                                      {"vel_rest_rmse", Statistic::ci95},
                                                      {"vel_rest_max_abs", Statistic::mean}};
    return columns;
}

std::size_t metric_index(const char* name) {
    const auto& columns = metric_columns();
    for (std::size_t c = 0; c < columns.size(); ++c)
        if (std::string(columns[c].name) == name) return c;
    throw std::logic_error(std::string("no metric column ") + name);
}

std::string column_name(const StatisticColumn& c) {
    return std::string(c.metric) + (c.statistic == Statistic::mean ? "_mean" : "_ci95");
}

void append_statistics(std::string& out, const LeaderboardEntry& entry,
                       const std::vector<StatisticColumn>& columns) {
    for (const StatisticColumn& c : columns) {
        const MeanWithInterval& m = entry.metrics.at(metric_index(c.metric));
        out += ',';
        append_csv_number(out, c.statistic == Statistic::mean ? m.mean : m.ci95);
    }
}

}  // namespace

std::string leaderboard_csv_header() {
    std::string header = "scenario,rate_hz,sensor,causal,rank,estimator,params,runs,failed";
    for (const auto& c : statistic_columns_before_timing()) header += "," + column_name(c);
    header += ",ns_per_sample_median";
    for (const auto& c : statistic_columns_after_timing()) header += "," + column_name(c);
    header += ",ns_p99_median,ns_max_max,samples";
    for (const auto& c : still_period_columns()) header += "," + column_name(c);
    header += ",vel_rest_max_abs_max,rest_samples";
    return header;
}

std::string leaderboard_csv_text(const std::vector<LeaderboardEntry>& board) {
    std::string text = leaderboard_csv_header() + "\n";
    for (const LeaderboardEntry& entry : board) {
        append_csv_text(text, entry.scenario);
        text += ',';
        append_number(text, entry.rate_hz);
        text += ',';
        append_csv_text(text, entry.sensor);
        text += entry.causal ? ",true," : ",false,";
        if (entry.rank > 0) text += std::to_string(entry.rank);
        text += ',';
        append_csv_text(text, entry.estimator);
        text += ',';
        append_csv_text(text, entry.params);
        text += ',' + std::to_string(entry.runs) + ',' + std::to_string(entry.failed);
        append_statistics(text, entry, statistic_columns_before_timing());
        text += ',';
        append_csv_number(text, entry.ns_per_sample_median);
        append_statistics(text, entry, statistic_columns_after_timing());
        text += ',';
        append_csv_number(text, entry.ns_p99_median);
        text += ',';
        append_csv_number(text, entry.ns_max_max);
        // Seed x joint values behind the velocity RMSE mean.
        text += ',' + std::to_string(entry.metrics.at(0).count);
        append_statistics(text, entry, still_period_columns());
        text += ',';
        append_csv_number(text, entry.vel_rest_max_abs_max);
        // Seed x joint values with a still period (a run without rest adds none).
        text += ',' + std::to_string(entry.metrics.at(metric_index("vel_rest_rmse")).count) + '\n';
    }
    return text;
}

void write_leaderboard_csv(const std::filesystem::path& file,
                           const std::vector<LeaderboardEntry>& board) {
    write_file_atomically(file, leaderboard_csv_text(board));
}

}  // namespace estbench

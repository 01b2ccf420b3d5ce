#include "report/tuned_leaderboard_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/csv_text.hpp"
#include "results/run_row.hpp"

#include <stdexcept>

namespace estbench {

namespace {

// Mean and 95 % CI half width over held-out seeds x joints, in this order.
constexpr const char* kStatisticMetrics[] = {"vel_rmse",    "acc_rmse",    "vel_nrmse", "acc_nrmse",
                                             "vel_delay_s", "acc_delay_s", "vel_jitter", "acc_jitter"};
constexpr const char* kMeanOnlyMetrics[] = {"vel_within_3sigma", "acc_within_3sigma", "vel_max_abs", "acc_max_abs"};

std::size_t metric_index(const std::string& name) {
    const auto& columns = metric_columns();
    for (std::size_t c = 0; c < columns.size(); ++c)
        if (columns[c].name == name) return c;
    throw std::logic_error("no metric column " + name);
}

}  // namespace

std::string tuned_leaderboard_csv_header() {
    std::string h = "scenario,rate_hz,sensor,causal,protocol,rank,estimator,params,at_bound,objective,trained_on,"
                    "training_seeds,held_out_seeds,search_space,tuning_metric,across_scenarios,training_value,"
                    "evaluations,runs,failed";
    for (const char* m : kStatisticMetrics) h += std::string(",") + m + "_mean," + m + "_ci95";
    for (const char* m : kMeanOnlyMetrics) h += std::string(",") + m + "_mean";
    h += ",values,ns_per_sample_median,note";
    return h;
}

std::string tuned_leaderboard_csv_text(const std::vector<TunedEntry>& board) {
    std::string out = tuned_leaderboard_csv_header() + "\n";
    for (const TunedEntry& e : board) {
        append_csv_text(out, e.scenario);
        out += ',';
        append_csv_number(out, e.rate_hz);
        out += ',';
        append_csv_text(out, e.sensor);
        out += e.causal ? ",1," : ",0,";
        append_csv_text(out, e.protocol);
        out += ',';
        if (e.rank > 0) out += std::to_string(e.rank);
        for (const std::string* text : {&e.estimator, &e.params, &e.at_bound, &e.objective, &e.trained_on,
                                        &e.training_seeds, &e.held_out_seeds, &e.search_space, &e.tuning_metric,
                                        &e.across_scenarios}) {
            out += ',';
            append_csv_text(out, *text);
        }
        out += ',';
        append_csv_number(out, e.training_value);
        out += ',' + std::to_string(e.evaluations) + ',' + std::to_string(e.runs) + ',' + std::to_string(e.failed);
        for (const char* m : kStatisticMetrics) {
            const MeanWithInterval& s = e.metrics.at(metric_index(m));
            out += ',';
            append_csv_number(out, s.mean);
            out += ',';
            append_csv_number(out, s.ci95);
        }
        for (const char* m : kMeanOnlyMetrics) {
            out += ',';
            append_csv_number(out, e.metrics.at(metric_index(m)).mean);
        }
        out += ',' + std::to_string(e.metrics.at(metric_index("vel_rmse")).count) + ',';
        append_csv_number(out, e.ns_per_sample_median);
        out += ',';
        append_csv_text(out, e.note);
        out += '\n';
    }
    return out;
}

void write_tuned_leaderboard_csv(const std::filesystem::path& file, const std::vector<TunedEntry>& board) {
    write_file_atomically(file, tuned_leaderboard_csv_text(board));
}

std::string robustness_csv_header() {
    return "rate_hz,sensor,estimator,scenario,self_vel_rmse,loso_vel_rmse,all_vel_rmse,loso_loss,all_loss,"
           "lo_sensor_sources,lo_sensor_worst_vel_rmse,lo_sensor_median_loss,lo_sensor_worst_loss,"
           "lo_sensor_worst_source,lo_rate_sources,lo_rate_worst_vel_rmse,lo_rate_median_loss,lo_rate_worst_loss,"
           "lo_rate_worst_source";
}

std::string robustness_csv_text(const std::vector<RobustnessRow>& rows) {
    std::string out = robustness_csv_header() + "\n";
    for (const RobustnessRow& r : rows) {
        append_csv_number(out, r.rate_hz);
        out += ',';
        append_csv_text(out, r.sensor);
        out += ',';
        append_csv_text(out, r.estimator);
        out += ',';
        append_csv_text(out, r.scenario);
        for (double v : {r.self_vel_rmse, r.loso_vel_rmse, r.all_vel_rmse, r.loso_loss, r.all_loss}) {
            out += ',';
            append_csv_number(out, v);
        }
        for (const TransferLoss* t : {&r.lo_sensor, &r.lo_rate}) {
            out += ',' + std::to_string(t->sources);
            for (double v : {t->worst_vel_rmse, t->median_loss, t->worst_loss}) {
                out += ',';
                if (t->sources > 0) append_csv_number(out, v);
            }
            out += ',';
            append_csv_text(out, t->worst_source);
        }
        out += '\n';
    }
    return out;
}

void write_robustness_csv(const std::filesystem::path& file, const std::vector<RobustnessRow>& rows) {
    write_file_atomically(file, robustness_csv_text(rows));
}

}  // namespace estbench

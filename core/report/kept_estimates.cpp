#include "report/kept_estimates.hpp"

#include "report/atomic_file.hpp"
#include "report/csv_text.hpp"
#include "report/number_text.hpp"

namespace estbench {

namespace {
void copy_rows(const JointMatrix& from, JointMatrix& to, const std::vector<std::size_t>& rows) {
    to.joint_count = from.joint_count;
    to.data.clear();
    if (from.data.empty()) return;
    for (std::size_t k : rows) to.append(from.row_data(k));
}
}  // namespace

KinematicSeries slice_window(const KinematicSeries& series, const TimeWindow& window,
                             std::size_t stride) {
    if (stride == 0) stride = 1;
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < series.sample_count(); k += stride) {
        const double t = series.time_s[k];
        if (t >= window.begin_s && t <= window.end_s) rows.push_back(k);
    }
    KinematicSeries out;
    out.joint_names = series.joint_names;
    for (std::size_t k : rows) out.time_s.push_back(series.time_s[k]);
    copy_rows(series.position_rad, out.position_rad, rows);
    copy_rows(series.velocity_rad_s, out.velocity_rad_s, rows);
    copy_rows(series.acceleration_rad_s2, out.acceleration_rad_s2, rows);
    copy_rows(series.position_variance, out.position_variance, rows);
    copy_rows(series.velocity_variance, out.velocity_variance, rows);
    copy_rows(series.acceleration_variance, out.acceleration_variance, rows);
    return out;
}

void write_estimates_index(const std::filesystem::path& file,
                           const std::vector<KeptEstimatesEntry>& entries) {
    std::string text = "estimator,params,scenario,rate_hz,sensor,seed,file\n";
    for (const auto& e : entries) {
        append_csv_text(text, e.estimator);
        text += ',';
        append_csv_text(text, e.params);
        text += ',';
        append_csv_text(text, e.scenario);
        text += ',';
        append_number(text, e.rate_hz);
        text += ',';
        append_csv_text(text, e.sensor);
        text += ',' + std::to_string(e.seed) + ',';
        append_csv_text(text, e.file);
        text += '\n';
    }
    write_file_atomically(file, text);
}

}  // namespace estbench

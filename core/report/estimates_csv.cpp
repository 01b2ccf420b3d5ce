#include "report/estimates_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/number_text.hpp"
#include "results/end_record.hpp"

#include <stdexcept>

namespace estbench {

namespace {

void check_shape(const KinematicSeries& s) {
    const std::size_t cells = s.sample_count() * s.joint_count();
    bool ok = s.velocity_rad_s.data.size() == cells && s.acceleration_rad_s2.data.size() == cells &&
              s.position_rad.data.size() == cells;
    if (s.has_variances())
        ok = ok && s.velocity_variance.data.size() == cells &&
             s.acceleration_variance.data.size() == cells;
    if (!ok) throw std::invalid_argument("estimates: matrix sizes do not match the time count");
}

void append_names(std::string& line, const char* prefix, const char* suffix, std::size_t n) {
    for (std::size_t j = 1; j <= n; ++j) line += "," + (prefix + std::to_string(j)) + suffix;
}

void append_row(std::string& line, const JointMatrix& m, std::size_t k) {
    for (std::size_t j = 0; j < m.joint_count; ++j) {
        line += ',';
        append_number(line, m.at(k, j));
    }
}

}  // namespace

std::string estimates_csv_header(std::size_t joint_count, bool with_variances) {
    std::string line = "t";
    append_names(line, "q", "", joint_count);
    append_names(line, "qd", "", joint_count);
    append_names(line, "qdd", "", joint_count);
    if (with_variances) {
        append_names(line, "qd", "_var", joint_count);
        append_names(line, "qdd", "_var", joint_count);
    }
    return line;
}

namespace {

void append_sample(std::string& chunk, const KinematicSeries& estimates, std::size_t k) {
    append_number(chunk, estimates.time_s[k]);
    append_row(chunk, estimates.position_rad, k);
    append_row(chunk, estimates.velocity_rad_s, k);
    append_row(chunk, estimates.acceleration_rad_s2, k);
    if (estimates.has_variances()) {
        append_row(chunk, estimates.velocity_variance, k);
        append_row(chunk, estimates.acceleration_variance, k);
    }
    chunk += '\n';
}

}  // namespace

void write_estimates_csv(const std::filesystem::path& file, const KinematicSeries& estimates) {
    check_shape(estimates);
    AtomicFileWriter writer(file);
    std::string chunk = estimates_csv_header(estimates.joint_count(), estimates.has_variances()) + "\n";
    constexpr std::size_t kChunkBytes = 1 << 20;  // write in ~1 MiB pieces, whatever the size
    for (std::size_t k = 0; k < estimates.sample_count(); ++k) {
        append_sample(chunk, estimates, k);
        if (chunk.size() >= kChunkBytes) {
            writer.write(chunk);
            chunk.clear();
        }
    }
    writer.write(chunk);
    writer.commit();
}

void write_kept_estimates_csv(const std::filesystem::path& file, const KinematicSeries& estimates) {
    check_shape(estimates);
    std::string text = estimates_csv_header(estimates.joint_count(), estimates.has_variances()) + "\n";
    for (std::size_t k = 0; k < estimates.sample_count(); ++k) append_sample(text, estimates, k);
    write_file_atomically(file, with_end_record(std::move(text), estimates.sample_count()));
}

}  // namespace estbench

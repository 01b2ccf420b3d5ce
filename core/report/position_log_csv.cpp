#include "report/position_log_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/number_text.hpp"

#include <stdexcept>

namespace estbench {

std::string position_log_csv_header(std::size_t joint_count) {
    std::string line = "t";
    for (std::size_t j = 1; j <= joint_count; ++j) line += ",q" + std::to_string(j);
    return line;
}

void write_position_log_csv(const std::filesystem::path& file, const PositionLog& log) {
    const std::size_t n = log.joint_count();
    if (log.position_rad.data.size() != log.sample_count() * n)
        throw std::invalid_argument("position log: matrix size does not match the time count");
    AtomicFileWriter writer(file);
    std::string chunk = position_log_csv_header(n) + "\n";
    constexpr std::size_t kChunkBytes = 1 << 20;
    for (std::size_t k = 0; k < log.sample_count(); ++k) {
        append_number(chunk, log.time_s[k]);
        for (std::size_t j = 0; j < n; ++j) {
            chunk += ',';
            append_number(chunk, log.position_rad.at(k, j));
        }
        chunk += '\n';
        if (chunk.size() >= kChunkBytes) {
            writer.write(chunk);
            chunk.clear();
        }
    }
    writer.write(chunk);
    writer.commit();
}

}  // namespace estbench

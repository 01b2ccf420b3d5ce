#include "input/read_position_log.hpp"

#include "input/csv_rows.hpp"
#include "input/log_readers.hpp"

namespace estbench {

LoadedLog read_position_log(const std::filesystem::path& file, LogFormat format,
                            const LogReadOptions& options) {
    if (format == LogFormat::rosbag ||
        (format == LogFormat::automatic && starts_like_rosbag(file))) {
        if (!std::filesystem::is_regular_file(file))
            throw LogReadError(file, 0, 0, "", "no such file; expected a ROS 1 bag");
        return read_rosbag_log(file, options);
    }
    CsvRows rows(file);
    std::vector<std::string_view> fields;
    if (!rows.next(fields))
        throw LogReadError(file, 0, 0, "", "the file is empty; " + expected_headers_text());
    const std::vector<std::string> header(fields.begin(), fields.end());
    if (format == LogFormat::automatic) {
        const auto detected = detect_log_format(header);
        if (!detected)
            rows.fail(1, header.front(), "unrecognised header; " + expected_headers_text());
        format = *detected;
    }
    LoadedLog loaded = format == LogFormat::rostopic ? read_rostopic_log(rows, header)
                                                     : read_plain_log(rows, header);
    if (loaded.log.sample_count() == 0)
        throw LogReadError(file, 0, 0, "", "no samples: the header is not followed by any data row");
    return loaded;
}

}  // namespace estbench

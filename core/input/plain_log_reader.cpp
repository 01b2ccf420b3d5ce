// Plain CSV logs: a header `t,q1,...,qN`, then one row per sample, t in seconds, q in radians.
// The joint columns must be named q1..qN in order: this catches, for instance, an estimates
// file (t,q1,..,qd1,..) passed back in as a log.
#include "input/csv_fields.hpp"
#include "input/log_readers.hpp"

#include <algorithm>
#include <charconv>

namespace estbench {

namespace {

constexpr const char* kPlainHeader = "a plain log's header is t,q1,...,qN";

void check_header(const CsvRows& rows, const std::vector<std::string>& header) {
    if (header.front() != "t")
        rows.fail(1, header.front(), "expected the column 't' (time in seconds); " +
                                         std::string(kPlainHeader));
    if (header.size() < 2)
        rows.fail(2, "", "missing column 'q1': expected at least one joint column; " +
                             std::string(kPlainHeader));
    for (std::size_t c = 1; c < header.size(); ++c) {
        const std::string expected = "q" + std::to_string(c);
        if (header[c] != expected)
            rows.fail(c + 1, header[c], "expected the column '" + expected + "'; " + kPlainHeader);
    }
}

// The shortest text that reads back as t: "0.1", not "0.10000000000000001".
std::string seconds_text(double t) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, t);
    return std::string(text, result.ptr);
}

}  // namespace

LoadedLog read_plain_log(CsvRows& rows, const std::vector<std::string>& header) {
    check_header(rows, header);
    const std::size_t joints = header.size() - 1;
    LoadedLog loaded;
    loaded.format = LogFormat::plain;
    PositionLog& log = loaded.log;
    log.joint_names = default_joint_names(joints);
    log.position_rad.joint_count = joints;

    std::vector<std::string_view> fields;
    std::vector<double> q(joints);
    std::size_t previous_line = 0;
    while (rows.next(fields)) {
        if (fields.size() != header.size())
            rows.fail(std::min(fields.size(), header.size()) + 1, "",
                      "expected " + std::to_string(header.size()) + " fields as in the header, got " +
                          std::to_string(fields.size()));
        const auto t = parse_finite_double(fields[0], "s");
        if (const auto* problem = std::get_if<std::string>(&t)) rows.fail(1, "t", *problem);
        const double time_s = std::get<double>(t);
        if (!log.time_s.empty() && !(time_s > log.time_s.back()))
            rows.fail(1, "t", "time " + seconds_text(time_s) + " s is not after " +
                                  seconds_text(log.time_s.back()) + " s on line " +
                                  std::to_string(previous_line) +
                                  "; times must strictly increase");
        for (std::size_t j = 0; j < joints; ++j) {
            const auto value = parse_finite_double(fields[j + 1], "rad");
            if (const auto* problem = std::get_if<std::string>(&value))
                rows.fail(j + 2, header[j + 1], *problem);
            q[j] = std::get<double>(value);
        }
        log.time_s.push_back(time_s);
        log.position_rad.append(q.data());
        log.missed_samples.push_back(0);
        previous_line = rows.line();
    }
    return loaded;
}

}  // namespace estbench

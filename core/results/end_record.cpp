#include "results/end_record.hpp"

#include "hashing/sha256.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace estbench {

std::string end_record(std::string_view body, std::size_t rows) {
    const std::string head = std::string(kEndRecordTag) + "rows=" + std::to_string(rows) + ",sha256=";
    return head + sha256_hex(std::string(body) + head) + "\n";
}

std::string with_end_record(std::string body, std::size_t rows) {
    std::string record = end_record(body, rows);
    body += record;
    return body;
}

EndRecordCheck check_end_record(std::string_view text) {
    EndRecordCheck check;
    if (text.empty() || text.back() != '\n') {
        check.problem = "it does not end with a complete line (cut short?)";
        return check;
    }
    // The last line: from after the second-to-last '\n' (or the start) to the final '\n'.
    const std::size_t previous = text.size() >= 2 ? text.rfind('\n', text.size() - 2) : std::string_view::npos;
    const std::size_t start = previous == std::string_view::npos ? 0 : previous + 1;
    const std::string_view line = text.substr(start, text.size() - 1 - start);
    if (line.substr(0, kEndRecordTag.size()) != kEndRecordTag) {
        check.problem = "its last line is not the end record '#end,rows=N,sha256=...' (cut short, or "
                        "written by an estbench without end records)";
        return check;
    }
    constexpr std::string_view kRows = "rows=", kDigest = ",sha256=";
    std::string_view rest = line.substr(kEndRecordTag.size());
    const std::size_t digest_at = rest.find(kDigest);
    if (rest.substr(0, kRows.size()) != kRows || digest_at == std::string_view::npos) {
        check.problem = "its end record is malformed: '" + std::string(line) + "'";
        return check;
    }
    const std::string_view rows_text = rest.substr(kRows.size(), digest_at - kRows.size());
    auto [ptr, error] = std::from_chars(rows_text.data(), rows_text.data() + rows_text.size(), check.rows);
    const std::string_view digest = rest.substr(digest_at + kDigest.size());
    if (rows_text.empty() || error != std::errc() || ptr != rows_text.data() + rows_text.size() ||
        digest.size() != 64) {
        check.problem = "its end record is malformed: '" + std::string(line) + "'";
        return check;
    }
    check.body_bytes = start;
    const std::size_t digest_offset = start + kEndRecordTag.size() + digest_at + kDigest.size();
    if (sha256_hex(text.substr(0, digest_offset)) != digest)
        check.problem = "its content does not match the SHA-256 of its end record (a byte was "
                        "changed, added or removed)";
    return check;
}

EndRecordCheck check_end_record_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        EndRecordCheck check;
        check.problem = "it cannot be read";
        return check;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return check_end_record(text.str());
}

}  // namespace estbench

// The end record that lets a per-run file (runs/<id>.csv, estimates/<id>.csv) prove it is
// whole. Its last line is
//   #end,rows=<data rows>,sha256=<64 hex digits>
// where the digest covers every byte before it: the whole file up to the end record, and the
// record's own "#end,rows=<N>,sha256=" (so that the row count cannot change unnoticed either). A file cut anywhere, or with any byte
// changed, added or removed, no longer matches its end record (or has none), so a reader can
// refuse it instead of using fewer rows or a shortened number.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace estbench {

// "#end,": how the end record starts (no CSV row of a run folder starts with '#').
inline constexpr std::string_view kEndRecordTag = "#end,";

// The end record line (with its '\n') for `body`, which holds `rows` data rows.
std::string end_record(std::string_view body, std::size_t rows);

// `body` followed by its end record.
std::string with_end_record(std::string body, std::size_t rows);

struct EndRecordCheck {
    std::string problem;        // empty when the file is whole
    std::size_t rows = 0;       // the row count the end record declares
    std::size_t body_bytes = 0; // bytes before the end record
    bool ok() const { return problem.empty(); }
};

// Checks `text` (a whole file's bytes) against its end record.
EndRecordCheck check_end_record(std::string_view text);

// Reads `file` and checks it; a file that cannot be read is a problem too.
EndRecordCheck check_end_record_file(const std::filesystem::path& file);

}  // namespace estbench

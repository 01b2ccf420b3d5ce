// Rows of a CSV file, split into trimmed fields by the Fast C++ CSV Parser (fccp). Keeps csv.h
// out of every other file. Blank lines are skipped; line numbers count every physical line.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace estbench {

class CsvRows {
public:
    // Opens the file. Throws LogReadError if it is missing, a folder, or cannot be read.
    explicit CsvRows(const std::filesystem::path& file);
    ~CsvRows();
    CsvRows(const CsvRows&) = delete;
    CsvRows& operator=(const CsvRows&) = delete;

    // Splits the next non-blank line into fields (comma-separated, surrounding spaces and tabs
    // trimmed, "double-quoted" fields unquoted). The views stay valid until the next call.
    // Returns false at the end of the file. Throws LogReadError on an unreadable line.
    bool next(std::vector<std::string_view>& fields);

    // The 1-based line number of the row last returned by next().
    std::size_t line() const { return line_; }
    const std::filesystem::path& file() const { return file_; }

    // Throws LogReadError for the row last returned, at a 1-based column (0: the whole row).
    [[noreturn]] void fail(std::size_t column, const std::string& column_name,
                           const std::string& problem) const;

private:
    struct Reader;
    std::filesystem::path file_;
    std::unique_ptr<Reader> reader_;
    std::size_t line_ = 0;
};

}  // namespace estbench

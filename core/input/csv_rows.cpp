#include "input/csv_rows.hpp"

#include "input/log_read_error.hpp"

#include <csv.h>

#include <cstring>
#include <system_error>

namespace estbench {

namespace {
// rostopic writes strings unquoted, but a spreadsheet may quote them; both parse the same.
using QuotePolicy = io::double_quote_escape<',', '"'>;
using TrimPolicy = io::trim_chars<' ', '\t'>;

bool is_blank(const char* line) {
    for (; *line != '\0'; ++line)
        if (*line != ' ' && *line != '\t') return false;
    return true;
}
}  // namespace

struct CsvRows::Reader {
    io::LineReader lines;
    explicit Reader(const std::string& file) : lines(file) {}
};

CsvRows::CsvRows(const std::filesystem::path& file) : file_(file) {
    std::error_code error;
    if (!std::filesystem::exists(file, error))
        throw LogReadError(file, 0, 0, "", "no such file");
    if (std::filesystem::is_directory(file, error))
        throw LogReadError(file, 0, 0, "", "is a folder, expected a CSV file");
    try {
        reader_ = std::make_unique<Reader>(file.string());
    } catch (const io::error::can_not_open_file& e) {
        throw LogReadError(file, 0, 0, "", std::string("cannot be opened: ") +
                                               std::strerror(e.errno_value));
    } catch (const std::exception& e) {
        throw LogReadError(file, 0, 0, "", std::string("cannot be read: ") + e.what());
    }
}

CsvRows::~CsvRows() = default;

bool CsvRows::next(std::vector<std::string_view>& fields) {
    fields.clear();
    char* line = nullptr;
    try {
        do {
            line = reader_->lines.next_line();
            if (line == nullptr) return false;
        } while (is_blank(line));
        line_ = reader_->lines.get_file_line();
        // fccp's own column splitter: chop at the separator, then trim and unquote.
        while (line != nullptr) {
            char* begin = nullptr;
            char* end = nullptr;
            io::detail::chop_next_column<QuotePolicy>(line, begin, end);
            TrimPolicy::trim(begin, end);
            QuotePolicy::unescape(begin, end);
            fields.emplace_back(begin, static_cast<std::size_t>(end - begin));
        }
    } catch (const io::error::escaped_string_not_closed&) {
        line_ = reader_->lines.get_file_line();
        fail(0, "", "a double quote opens a field that is never closed");
    } catch (const io::error::line_length_limit_exceeded&) {
        line_ = reader_->lines.get_file_line();
        fail(0, "", "line is longer than 16 MiB; is this a CSV file?");
    } catch (const LogReadError&) {
        throw;
    } catch (const std::exception& e) {
        throw LogReadError(file_, line_, 0, "", std::string("cannot be read: ") + e.what());
    }
    return true;
}

void CsvRows::fail(std::size_t column, const std::string& column_name,
                   const std::string& problem) const {
    throw LogReadError(file_, line_, column, column_name, problem);
}

}  // namespace estbench

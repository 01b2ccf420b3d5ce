#include "input/csv_rows.hpp"

#include "input/log_read_error.hpp"

#include <csv.h>

#include <cerrno>
#include <cstdio>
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

// The file's bytes, with a '\n' added after a last line that has none. fccp's LineReader reads
// one byte past the data when the last line is unterminated (csv.h next_line: buffer[line_end]
// before line_end != data_end); if that stale byte of its reused 48 MiB buffer happens to be a
// '\n', it steps past the end of the data and the next call runs off the buffer (found by
// fuzz_plain_csv, whose buffer is recycled). With every line terminated, the scan always stops
// at a byte read from the file.
class NewlineTerminatedFile : public io::ByteSourceBase {
public:
    explicit NewlineTerminatedFile(std::FILE* file) : file_(file) { std::setvbuf(file, nullptr, _IONBF, 0); }
    ~NewlineTerminatedFile() override { std::fclose(file_); }
    int read(char* buffer, int size) override {
        auto n = static_cast<int>(std::fread(buffer, 1, static_cast<std::size_t>(size), file_));
        if (n > 0) {
            last_ = buffer[n - 1];
            any_read_ = true;
        }
        // fread is short on a regular file only at its end (or an error: then the file ends here).
        if (n < size && !terminated_ && any_read_ && last_ != '\n') {
            buffer[n++] = '\n';
            terminated_ = true;
        }
        return n;
    }

private:
    std::FILE* file_;
    char last_ = '\0';  // the last byte read, once any_read_
    bool any_read_ = false;
    bool terminated_ = false;
};

struct CsvRows::Reader {
    io::LineReader lines;
    Reader(const std::string& file, std::FILE* handle)
        : lines(file, std::make_unique<NewlineTerminatedFile>(handle)) {}
};

CsvRows::CsvRows(const std::filesystem::path& file) : file_(file) {
    std::error_code error;
    if (!std::filesystem::exists(file, error))
        throw LogReadError(file, 0, 0, "", "no such file");
    if (std::filesystem::is_directory(file, error))
        throw LogReadError(file, 0, 0, "", "is a folder, expected a CSV file");
    std::FILE* handle = std::fopen(file.c_str(), "rb");
    if (handle == nullptr)
        throw LogReadError(file, 0, 0, "", std::string("cannot be opened: ") + std::strerror(errno));
    try {
        reader_ = std::make_unique<Reader>(file.string(), handle);  // owns handle from here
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

// The one error every log reader throws: it names the file, the line and the column (when the
// problem has one) and says what was expected, so a user can fix the file without a debugger.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace estbench {

class LogReadError : public std::runtime_error {
public:
    // line and column are 1-based; 0 means "not about one line" / "not about one column".
    LogReadError(std::filesystem::path file, std::size_t line, std::size_t column,
                 std::string column_name, std::string problem);

    const std::filesystem::path& file() const { return file_; }
    std::size_t line() const { return line_; }
    std::size_t column() const { return column_; }
    const std::string& column_name() const { return column_name_; }
    const std::string& problem() const { return problem_; }

private:
    std::filesystem::path file_;
    std::size_t line_;
    std::size_t column_;
    std::string column_name_;
    std::string problem_;
};

}  // namespace estbench

#include "input/log_read_error.hpp"

namespace estbench {

namespace {

// "log.csv: line 12, column 3 (q2): expected a finite number, got 'nan'"
std::string compose(const std::filesystem::path& file, std::size_t line, std::size_t column,
                    const std::string& column_name, const std::string& problem) {
    std::string text = file.string();
    if (line > 0) text += ": line " + std::to_string(line);
    if (column > 0) {
        text += (line > 0 ? ", column " : ": column ") + std::to_string(column);
        if (!column_name.empty()) text += " (" + column_name + ")";
    }
    return text + ": " + problem;
}

}  // namespace

LogReadError::LogReadError(std::filesystem::path file, std::size_t line, std::size_t column,
                           std::string column_name, std::string problem)
    : std::runtime_error(compose(file, line, column, column_name, problem)),
      file_(std::move(file)), line_(line), column_(column), column_name_(std::move(column_name)),
      problem_(std::move(problem)) {}

}  // namespace estbench

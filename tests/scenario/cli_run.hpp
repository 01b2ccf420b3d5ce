// Runs the estbench command line from a test and captures what it printed.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace estbench::test {

struct CliResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

inline std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline CliResult run_cli(const std::string& arguments, const std::filesystem::path& folder) {
    const std::filesystem::path log = folder / "cli_output.txt";
    const std::string command =
        std::string("\"") + ESTBENCH_CLI + "\" " + arguments + " > \"" + log.string() + "\" 2>&1";
    const int status = std::system(command.c_str());
    CliResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.output = read_text(log);
    return result;
}

inline std::size_t line_count(const std::string& text) {
    std::size_t lines = 0;
    for (char c : text) lines += c == '\n';
    return lines;
}

inline std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace estbench::test

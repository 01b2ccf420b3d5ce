// Running the estbench command line from a test, and comparing run folders' tables.
#pragma once

#include "input/csv_rows.hpp"
#include "support/scratch_dir.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace estbench::testing {

inline const std::filesystem::path kFixtures =
    std::filesystem::path(ESTBENCH_SOURCE_DIR) / "tests" / "fixtures" / "matrix";

struct CliResult {
    int exit_status = -1;
    std::string output;  // stdout and stderr
};

// Runs `estbench <arguments>` (arguments already shell-quoted where needed).
// Runs a shell script with /bin/sh; stdout and stderr together.
inline CliResult run_shell(const std::string& script) {
    CliResult result;
    std::FILE* pipe = ::popen(("(" + script + ") 2>&1").c_str(), "r");
    if (pipe == nullptr) return result;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
    const int status = ::pclose(pipe);
    result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

inline CliResult run_cli(const std::string& arguments) {
    return run_shell(std::string("'") + ESTBENCH_CLI + "' " + arguments);
}

inline std::string shell_quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// A CSV file's rows as fields, without the columns whose header starts with "ns_" (the
// host-dependent timing columns) and without a per-run file's end record ("#end,...").
inline std::vector<std::vector<std::string>> rows_without_timing(const std::filesystem::path& file) {
    CsvRows csv(file);
    std::vector<std::string_view> fields;
    std::vector<bool> keep;
    std::vector<std::vector<std::string>> rows;
    while (csv.next(fields)) {
        if (!fields.empty() && fields[0].substr(0, 4) == "#end") continue;
        if (keep.empty())
            for (auto f : fields) keep.push_back(f.rfind("ns_", 0) != 0);
        std::vector<std::string> row;
        for (std::size_t c = 0; c < fields.size(); ++c)
            if (c >= keep.size() || keep[c]) row.emplace_back(fields[c]);
        rows.push_back(std::move(row));
    }
    return rows;
}

// Index of a column by name in rows_without_timing's header row.
inline std::size_t column(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
    for (std::size_t c = 0; c < rows.at(0).size(); ++c)
        if (rows[0][c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

}  // namespace estbench::testing

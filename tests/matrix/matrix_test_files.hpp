// Writes matrix texts to temporary files for the matrix tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace estbench::test {

// The folder of this test process's matrix files, removed when the process exits.
inline const std::filesystem::path& matrix_test_folder() {
    struct Folder {
        std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("estbench-matrix-" + std::to_string(::getpid()));
        Folder() { std::filesystem::create_directories(path); }
        ~Folder() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Folder folder;
    return folder.path;
}

// A file <tmp>/estbench-matrix-<pid>/<name> holding `text`.
inline std::filesystem::path write_matrix_file(const std::string& name, const std::string& text) {
    const auto& folder = matrix_test_folder();
    const auto file = folder / name;
    std::ofstream(file) << text;
    return file;
}

// The smallest valid matrix, to which tests add or change a line.
inline std::string minimal_matrix(const std::string& extra = "") {
    return "name: small\n"
           "scenarios: [a.yaml]\n"
           "rates_hz: [50, 100]\n"
           "sensors:\n"
           "  paper:\n"
           "    noise: {kind: uniform, bound_rad: 0.026}\n"
           "seeds: [1, 2]\n"
           "estimators:\n"
           "  - plugin: kalman\n" +
           extra;
}

}  // namespace estbench::test

// Fuzzes the matrix YAML reader (load_matrix). Scenario paths are only resolved, not loaded.
#include "fuzz_input.hpp"
#include "matrix/matrix_file.hpp"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = estbench::fuzz::write_input("matrix.yaml", estbench::fuzz::as_text(data, size));
    try {
        estbench::load_matrix(file);
    } catch (const std::exception&) {
    }
    return 0;
}

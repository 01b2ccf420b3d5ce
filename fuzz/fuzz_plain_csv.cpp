// Fuzzes the plain CSV log reader (t,q1..qN) through read_position_log.
#include "fuzz_input.hpp"
#include "input/read_position_log.hpp"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = estbench::fuzz::write_input("plain.csv", estbench::fuzz::as_text(data, size));
    try {
        estbench::read_position_log(file, estbench::LogFormat::plain);
    } catch (const std::exception&) {
    }
    return 0;
}

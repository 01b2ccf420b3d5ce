// Fuzzes the `rostopic echo -p /joint_states` CSV log reader through read_position_log.
#include "fuzz_input.hpp"
#include "input/read_position_log.hpp"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = estbench::fuzz::write_input("rostopic.csv", estbench::fuzz::as_text(data, size));
    try {
        estbench::read_position_log(file, estbench::LogFormat::rostopic);
    } catch (const std::exception&) {
    }
    return 0;
}

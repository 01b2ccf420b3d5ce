// Fuzzes the scenario YAML reader (load_scenario). The scenario is written into a folder of its
// own that links `robots` to the source tree's robots/, so that inputs naming
// robots/jaco2/j2n6s300.urdf (as the seeds do) get past the robot into the trajectory readers.
#include "fuzz_input.hpp"
#include "scenario/scenario.hpp"

#include <exception>
#include <system_error>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path folder = [] {
        const auto dir = estbench::fuzz::scratch_file("scenario");
        std::filesystem::create_directories(dir);
        std::error_code error;
        std::filesystem::create_directory_symlink(std::filesystem::path(ESTBENCH_SOURCE_DIR) / "robots",
                                                  dir / "robots", error);
        return dir;
    }();
    const auto file = folder / "scenario.yaml";
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        estbench::load_scenario(file);
    } catch (const std::exception&) {
    }
    return 0;
}

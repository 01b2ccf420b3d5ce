// Shared by the fuzz targets: the readers take file paths, so each input is written to a file
// of this process's own in /dev/shm (memory, not disk) and read back by the real reader.
// Errors the reader reports (exceptions derived from std::exception) are the expected answer
// to a malformed file; anything else (a crash, a sanitizer report, a hang) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace estbench::fuzz {

inline std::filesystem::path scratch_file(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::exists("/dev/shm")
                                          ? std::filesystem::path("/dev/shm")
                                          : std::filesystem::temp_directory_path();
    return dir / ("estbench-fuzz-" + std::to_string(::getpid()) + "-" + name);
}

inline std::filesystem::path write_input(const std::string& name, std::string_view bytes) {
    const auto file = scratch_file(name);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace estbench::fuzz

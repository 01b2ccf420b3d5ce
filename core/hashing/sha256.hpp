// SHA-256 digests as lowercase hex text: run ids, the matrix's hash, plugin file hashes.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace estbench {

class HashError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// 64 hex digits.
std::string sha256_hex(std::string_view bytes);

// 64 hex digits of the file's bytes. Throws HashError naming the file if it cannot be read.
std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace estbench

// The scenario's content hash: the truth-cache key.
#pragma once

#include <filesystem>
#include <string>

namespace estbench {

// SHA-256 (64 hex digits) over a format tag and the SHA-256 of each file's bytes, in order:
// the scenario file, the URDF and the side file. Throws HashError naming a file it cannot read.
std::string scenario_content_hash(const std::filesystem::path& scenario_file,
                                  const std::filesystem::path& urdf_file,
                                  const std::filesystem::path& side_file);

}  // namespace estbench

#include "scenario/scenario_hash.hpp"

#include "hashing/sha256.hpp"

namespace estbench {

std::string scenario_content_hash(const std::filesystem::path& scenario_file,
                                  const std::filesystem::path& urdf_file,
                                  const std::filesystem::path& side_file) {
    // The tag changes if the meaning of a scenario file ever changes, so old caches go stale.
    std::string digest_input = "estbench-scenario-v1\n";
    for (const auto& file : {scenario_file, urdf_file, side_file})
        digest_input += sha256_file_hex(file) + "\n";
    return sha256_hex(digest_input);
}

}  // namespace estbench

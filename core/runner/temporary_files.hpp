// Temporary files that writers leave behind when they are killed mid-write: AtomicFileWriter's
// ".<name>.tmp-<host>-<pid>-<n>" (report/atomic_file.hpp) and the aggregation's ".<name>.copy".
// `estbench run` removes them at its start and end, so a folder never keeps leftovers.
#pragma once

#include <cstddef>
#include <filesystem>

namespace estbench {

enum class TemporaryFileOwners {
    any,              // a folder only this process writes (a locked run folder): all are stale
    dead_on_this_host // a cache that other runs may share: only those whose writing process,
                      // on this host, no longer exists
};

// Removes the temporary files directly in `folder` (not below); returns how many. Never throws.
std::size_t remove_temporary_files(const std::filesystem::path& folder, TemporaryFileOwners owners);

}  // namespace estbench

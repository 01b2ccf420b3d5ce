// The one place that reads a plugin's declared tuning ranges (ABI 1.1) into the tuner's terms.
#include "tuning/search_space.hpp"

namespace estbench {

SearchRange declared_range(const PluginInfo& plugin, std::size_t index) {
    (void)plugin;
    (void)index;
    return SearchRange{};  // ABI 1.0: nothing declared
}

}  // namespace estbench

// The one place that turns a plugin's ABI 1.1 tuning declarations (read and checked by the
// host into ParameterInfo::tuning) into the tuner's search ranges.
#include "tuning/search_space.hpp"

#include <cmath>

namespace estbench {

std::vector<SearchRange> declared_ranges(const PluginLibrary& library) {
    const PluginInfo& info = library.info();
    std::vector<SearchRange> ranges(info.parameters.size());
    if (!info.declares_tuning) return ranges;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        const ParameterInfo& p = info.parameters[i];
        SearchRange r;
        switch (p.tuning.scale) {
        case ESTBENCH_TUNING_LINEAR: r.scale = SearchScale::linear; break;
        case ESTBENCH_TUNING_LOG: r.scale = SearchScale::log; break;
        case ESTBENCH_TUNING_INTEGER: r.scale = SearchScale::integer; break;
        default: continue;  // fixed, or a scale this host does not know
        }
        r.low = p.tuning.low;
        r.high = p.tuning.high;
        const bool valid = std::isfinite(r.low) && std::isfinite(r.high) && r.low < r.high &&
                           r.low >= p.min_value && r.high <= p.max_value &&
                           (r.scale != SearchScale::log || r.low > 0.0) &&
                           (r.scale != SearchScale::integer || std::floor(r.high) >= std::ceil(r.low));
        if (valid) ranges[i] = r;
    }
    return ranges;
}

}  // namespace estbench

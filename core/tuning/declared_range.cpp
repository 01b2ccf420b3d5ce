// The one place that reads a plugin's ABI 1.1 tuning declarations (the descriptor's `tuning`
// table and `warmup_s`), each only when the descriptor's struct_size covers it.
#include "tuning/estimator_setup.hpp"
#include "tuning/search_space.hpp"

#include <cmath>
#include <cstddef>

namespace estbench {

namespace {

template <class Field>
bool covers(const estbench_descriptor& d, std::size_t offset, const Field&) {
    return d.struct_size >= offset + sizeof(Field);
}

}  // namespace

std::vector<SearchRange> declared_ranges(const PluginLibrary& library) {
    const estbench_descriptor& d = library.descriptor();
    const PluginInfo& info = library.info();
    std::vector<SearchRange> ranges(info.parameters.size());
    if (!covers(d, offsetof(estbench_descriptor, tuning), d.tuning) || d.tuning == nullptr) return ranges;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        const estbench_tuning_range& t = d.tuning[i];
        const ParameterInfo& p = info.parameters[i];
        SearchRange r;
        switch (t.scale) {
        case ESTBENCH_TUNING_LINEAR: r.scale = SearchScale::linear; break;
        case ESTBENCH_TUNING_LOG: r.scale = SearchScale::log; break;
        case ESTBENCH_TUNING_INTEGER: r.scale = SearchScale::integer; break;
        default: continue;  // fixed, or a scale this host does not know
        }
        r.low = t.low;
        r.high = t.high;
        const bool valid = std::isfinite(r.low) && std::isfinite(r.high) && r.low < r.high &&
                           r.low >= p.min_value && r.high <= p.max_value &&
                           (r.scale != SearchScale::log || r.low > 0.0) &&
                           (r.scale != SearchScale::integer || std::floor(r.high) >= std::ceil(r.low));
        if (valid) ranges[i] = r;
    }
    return ranges;
}

double plugin_warmup_s(const PluginLibrary& library) {
    const estbench_descriptor& d = library.descriptor();
    if (!covers(d, offsetof(estbench_descriptor, warmup_s), d.warmup_s)) return 0.0;
    return std::isfinite(d.warmup_s) && d.warmup_s > 0.0 ? d.warmup_s : 0.0;
}

}  // namespace estbench

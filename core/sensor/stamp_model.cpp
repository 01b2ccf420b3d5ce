// Stamps from sampling instants. Order: arrival (receipt: instant + delay + spread), bunching
// (a held message arrives with the first message after its hold-up), first in first out (a
// message cannot arrive before its predecessor on one connection), stamping error, then the
// strict increase the estimator interface requires. docs/sensors.md gives the closed forms.
#include "sensor/stamp_model.hpp"

#include <algorithm>

namespace estbench {

namespace {
constexpr std::uint64_t stamp_error_stream = 3;
constexpr std::uint64_t stamp_spread_stream = 4;
constexpr std::uint64_t stamp_bunch_stream = 5;
}  // namespace

StampDrawer::StampDrawer(const StampModel& model, std::uint64_t seed)
    : model_(model),
      error_(seed, stamp_error_stream),
      spread_(seed, stamp_spread_stream),
      bunch_(model.bunch_probability, model.bunch_mean_messages, seed, stamp_bunch_stream) {}

StampDraws StampDrawer::next() {
    StampDraws draws;
    if (model_.error_bound_s > 0.0) draws.error_unit = error_.uniform_symmetric();
    if (model_.delay_spread_s > 0.0) draws.spread_unit = spread_.uniform01();
    draws.held = bunch_.next();
    return draws;
}

std::vector<double> stamp_times(const StampModel& model, const std::vector<double>& instants_s,
                                const std::vector<StampDraws>& draws) {
    const std::size_t n = instants_s.size();
    std::vector<double> stamps(instants_s);
    if (model.at == StampSource::receipt) {
        for (std::size_t k = 0; k < n; ++k)
            stamps[k] = instants_s[k] + model.delay_s + model.delay_spread_s * draws[k].spread_unit;
        // A held message arrives with the next message that is not held (backwards, so that a
        // run of held messages all take the release's arrival); held at the end: its own.
        for (std::size_t k = n; k-- > 1;)
            if (draws[k - 1].held) stamps[k - 1] = std::max(stamps[k - 1], stamps[k]);
        for (std::size_t k = 1; k < n; ++k) stamps[k] = std::max(stamps[k], stamps[k - 1]);
    }
    for (std::size_t k = 0; k < n; ++k) stamps[k] += model.error_bound_s * draws[k].error_unit;
    for (std::size_t k = 1; k < n; ++k)
        if (!(stamps[k] >= stamps[k - 1] + model.min_spacing_s)) stamps[k] = stamps[k - 1] + model.min_spacing_s;
    return stamps;
}

}  // namespace estbench

#include "sensor/sample_instants.hpp"

#include <stdexcept>
#include <string>

namespace estbench {

void move_estimates_to_sample_instants(KinematicSeries& estimates, const PositionLog& log) {
    if (log.sample_time_s.empty()) return;
    if (log.sample_time_s.size() != log.time_s.size())
        throw std::invalid_argument("the log has " + std::to_string(log.sample_time_s.size()) +
                                    " sample instants for " + std::to_string(log.time_s.size()) + " stamps");
    if (estimates.time_s.size() > log.time_s.size())
        throw std::invalid_argument("more estimates than samples");
    for (std::size_t k = 0; k < estimates.time_s.size(); ++k) {
        if (estimates.time_s[k] != log.time_s[k])
            throw std::invalid_argument("estimate " + std::to_string(k) + " is not at its sample's stamp");
        estimates.time_s[k] = log.sample_time_s[k];
    }
}

}  // namespace estbench

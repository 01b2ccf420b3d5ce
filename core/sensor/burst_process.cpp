#include "sensor/burst_process.hpp"

namespace estbench {

BurstProcess::BurstProcess(double probability, double mean_length, std::uint64_t seed,
                           std::uint64_t stream)
    : probability_(probability), continue_probability_(1.0 - 1.0 / mean_length), random_(seed, stream) {}

bool BurstProcess::next() {
    if (remaining_in_burst_ > 0) {
        --remaining_in_burst_;
        return true;
    }
    if (probability_ <= 0.0 || !(random_.uniform01() < probability_)) return false;
    // The whole length is drawn at the start: 1 + the number of continuations.
    std::uint64_t length = 1;
    while (continue_probability_ > 0.0 && random_.uniform01() < continue_probability_) ++length;
    remaining_in_burst_ = length - 1;
    ++bursts_started_;
    return true;
}

}  // namespace estbench

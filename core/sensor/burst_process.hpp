// Bursts of consecutive events, step by step: the one process behind dropped samples
// (`drops`), repeated stale readings (`repeats`) and messages held up in a bunch
// (`stamp.bunching`). At a step outside a burst a burst starts with probability p; its length
// is geometric on 1, 2, ... with mean m (each further step continues it with probability
// 1 - 1/m). Bursts can follow each other directly: the step after a burst is outside one.
//
// Random numbers, from the caller's stream: one uniform per step outside a burst (none when
// p = 0), plus one per continuation decision when a burst starts (none when m = 1); none while
// a burst runs out. docs/sensors.md derives the statistics.
#pragma once

#include "sensor/portable_random.hpp"

#include <cstdint>

namespace estbench {

class BurstProcess {
public:
    BurstProcess(double probability, double mean_length, std::uint64_t seed, std::uint64_t stream);

    // Whether this step lies in a burst (its first step or a later one).
    bool next();
    // How many bursts have started so far (for the statistics' tests).
    std::uint64_t bursts_started() const { return bursts_started_; }

private:
    double probability_;
    double continue_probability_;
    PortableRandom random_;
    std::uint64_t remaining_in_burst_ = 0;
    std::uint64_t bursts_started_ = 0;
};

}  // namespace estbench

// Thrown when a trajectory is built from parameters it cannot honour (negative duration,
// mismatched joint counts, ramps longer than the motion). The scenario reader checks its
// inputs first so that users see file and line; this is the last line of defence.
#pragma once

#include <stdexcept>

namespace estbench {

class TrajectoryError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

}  // namespace estbench

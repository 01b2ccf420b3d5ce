// The derivative-free searches of the tuning protocol, on the unit cube [0, 1]^d, by NLopt:
// a global phase (GN_DIRECT_L, deterministic: DIRECT's hyper-rectangle division, locally
// biased) and a local refinement (LN_BOBYQA from a given start). Each phase evaluates the
// objective at most its budget of times; every evaluation is returned, in order.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace estbench {

struct UnitEvaluation {
    std::vector<double> point;  // in [0, 1]^d
    double value = 0.0;         // the objective (lower is better)
};

using UnitObjective = std::function<double(const std::vector<double>&)>;

// At most `budget` evaluations of `objective` over [0, 1]^dimensions by GN_DIRECT_L.
std::vector<UnitEvaluation> global_search(std::size_t dimensions, std::size_t budget,
                                          const UnitObjective& objective);

// At most `budget` evaluations by LN_BOBYQA from `start` (initial step 0.1 of the cube).
std::vector<UnitEvaluation> local_search(const std::vector<double>& start, std::size_t budget,
                                         const UnitObjective& objective);

// The index of the lowest value (the first one on ties); `history` must not be empty.
std::size_t best_index(const std::vector<UnitEvaluation>& history);

}  // namespace estbench

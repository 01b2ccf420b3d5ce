#include "tuning/optimizer.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <stdexcept>

namespace estbench {

namespace {

// NLopt's callback: evaluates until the budget is spent, then stops the optimizer (the
// evaluation asked for after that is not made, so the count is exact).
struct Counted {
    const UnitObjective& objective;
    std::size_t budget;
    nlopt::opt* optimizer = nullptr;
    std::vector<UnitEvaluation> history;
};

double callback(unsigned n, const double* x, double* gradient, void* data) {
    (void)gradient;  // derivative-free algorithms only
    auto& counted = *static_cast<Counted*>(data);
    if (counted.history.size() >= counted.budget) {
        counted.optimizer->force_stop();
        return HUGE_VAL;
    }
    std::vector<double> point(x, x + n);
    double value = counted.objective(point);
    if (!std::isfinite(value)) value = HUGE_VAL;  // NLopt needs an ordered value
    counted.history.push_back({std::move(point), value});
    return value;
}

std::vector<UnitEvaluation> run(nlopt::algorithm algorithm, std::vector<double> start,
                                std::size_t budget, const UnitObjective& objective) {
    if (budget == 0 || start.empty()) return {};
    const auto n = static_cast<unsigned>(start.size());
    nlopt::srand(1);  // neither algorithm draws random numbers; fixed anyway
    nlopt::opt optimizer(algorithm, n);
    optimizer.set_lower_bounds(std::vector<double>(n, 0.0));
    optimizer.set_upper_bounds(std::vector<double>(n, 1.0));
    Counted counted{objective, budget, &optimizer, {}};
    optimizer.set_min_objective(callback, &counted);
    optimizer.set_maxeval(static_cast<int>(budget) + 1);
    optimizer.set_xtol_abs(1e-9);
    if (algorithm == nlopt::LN_BOBYQA) optimizer.set_initial_step(0.1);
    double value = 0.0;
    try {
        optimizer.optimize(start, value);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::invalid_argument&) {
        // A degenerate problem NLopt refuses: the evaluations made so far stand.
    }
    return counted.history;
}

}  // namespace

std::vector<UnitEvaluation> global_search(std::size_t dimensions, std::size_t budget,
                                          const UnitObjective& objective) {
    return run(nlopt::GN_DIRECT_L, std::vector<double>(dimensions, 0.5), budget, objective);
}

std::vector<UnitEvaluation> local_search(const std::vector<double>& start, std::size_t budget,
                                         const UnitObjective& objective) {
    return run(nlopt::LN_BOBYQA, start, budget, objective);
}

std::size_t best_index(const std::vector<UnitEvaluation>& history) {
    if (history.empty()) throw std::invalid_argument("best_index: empty history");
    std::size_t best = 0;
    for (std::size_t i = 1; i < history.size(); ++i)
        if (history[i].value < history[best].value) best = i;
    return best;
}

}  // namespace estbench

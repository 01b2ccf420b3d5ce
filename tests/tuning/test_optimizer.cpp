// The NLopt searches find a planted optimum of a synthetic objective, never exceed their
// budget, and repeat themselves exactly.
#include "tuning/optimizer.hpp"
#include "tuning/search_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

double bowl(const std::vector<double>& u, const std::vector<double>& centre) {
    double sum = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) sum += (u[i] - centre[i]) * (u[i] - centre[i]);
    return 1.0 + sum;
}

std::vector<UnitEvaluation> global_then_local(std::size_t d, std::size_t global_budget, std::size_t local_budget,
                                              const UnitObjective& f) {
    std::vector<UnitEvaluation> history = global_search(d, global_budget, f);
    const auto local = local_search(history[best_index(history)].point, local_budget, f);
    history.insert(history.end(), local.begin(), local.end());
    return history;
}

TEST(Optimizer, FindsAPlantedOptimumInTwoDimensions) {
    const std::vector<double> centre{0.3141, 0.7777};
    const auto history = global_then_local(2, 20, 30, [&](const auto& u) { return bowl(u, centre); });
    const UnitEvaluation& best = history[best_index(history)];
    EXPECT_NEAR(best.point[0], centre[0], 1e-3);
    EXPECT_NEAR(best.point[1], centre[1], 1e-3);
    EXPECT_NEAR(best.value, 1.0, 1e-6);
}

TEST(Optimizer, FindsAPlantedOptimumInOneDimension) {
    const std::vector<double> centre{0.0625};
    const auto history = global_then_local(1, 12, 12, [&](const auto& u) { return bowl(u, centre); });
    EXPECT_NEAR(history[best_index(history)].point[0], centre[0], 1e-4);
}

TEST(Optimizer, FindsAPlantedParameterOnALogScale) {
    // The objective is a bowl in log10(q) with its minimum at q = 0.0123 in [1e-6, 1e3].
    SearchSpace space;
    space.base_values = {0.0};
    space.dimensions.push_back({"q", 0, {SearchScale::log, 1e-6, 1e3}, false});
    const double planted = 0.0123;
    const UnitObjective f = [&](const std::vector<double>& u) {
        const double q = space.values_at(u)[0];
        return std::pow(std::log10(q) - std::log10(planted), 2.0);
    };
    const auto history = global_then_local(1, 24, 12, f);
    const double q = space.values_at(history[best_index(history)].point)[0];
    EXPECT_NEAR(std::log10(q), std::log10(planted), 1e-3);
}

TEST(Optimizer, NeverEvaluatesMoreThanItsBudget) {
    std::size_t calls = 0;
    const UnitObjective f = [&](const std::vector<double>& u) { ++calls; return bowl(u, {0.9, 0.1, 0.5}); };
    EXPECT_LE(global_search(3, 17, f).size(), 17u);
    EXPECT_LE(calls, 17u);
    calls = 0;
    EXPECT_LE(local_search({0.5, 0.5, 0.5}, 9, f).size(), 9u);
    EXPECT_LE(calls, 9u);
    EXPECT_TRUE(local_search({0.5}, 0, f).empty());
}

TEST(Optimizer, SameObjectiveGivesTheSameHistory) {
    const UnitObjective f = [](const std::vector<double>& u) {
        return std::sin(7.0 * u[0]) + std::cos(5.0 * u[1]) + u[0] * u[1];
    };
    const auto a = global_then_local(2, 15, 10, f);
    const auto b = global_then_local(2, 15, 10, f);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].point, b[i].point);
        EXPECT_EQ(a[i].value, b[i].value);
    }
}

TEST(Optimizer, AFailedEvaluationIsOrderedNotFatal) {
    // NaN (a failure) becomes +inf for NLopt; the search goes on and finds the finite optimum.
    const UnitObjective f = [](const std::vector<double>& u) {
        return u[0] < 0.2 ? std::nan("") : (u[0] - 0.6) * (u[0] - 0.6);
    };
    const auto history = global_then_local(1, 10, 10, f);
    EXPECT_NEAR(history[best_index(history)].point[0], 0.6, 1e-3);
}

}  // namespace
}  // namespace estbench

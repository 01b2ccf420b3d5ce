// Summary statistics for the leaderboard: means with Student-t confidence intervals, medians.
#pragma once

#include <cstddef>
#include <vector>

namespace estbench {

struct MeanWithInterval {
    double mean;         // NaN when there are no values
    double ci95;         // half width of the 95 % confidence interval of the mean:
                         // t(0.975, n - 1) * s / sqrt(n), s the sample standard deviation;
                         // NaN when n < 2
    std::size_t count;   // values used (non-finite values are left out)
};

MeanWithInterval mean_with_ci95(const std::vector<double>& values);

// Median of the finite values (mean of the middle two for an even count); NaN if none.
double median_of(std::vector<double> values);

// Largest finite value; NaN if none.
double max_of(const std::vector<double>& values);

}  // namespace estbench

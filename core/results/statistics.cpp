#include "results/statistics.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace estbench {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finite_only(const std::vector<double>& values) {
    std::vector<double> kept;
    kept.reserve(values.size());
    for (double v : values)
        if (std::isfinite(v)) kept.push_back(v);
    return kept;
}
}  // namespace

MeanWithInterval mean_with_ci95(const std::vector<double>& values) {
    const std::vector<double> x = finite_only(values);
    const std::size_t n = x.size();
    if (n == 0) return {kNaN, kNaN, 0};
    // Summed in the given order: the same rows give the same bits.
    double sum = 0.0;
    for (double v : x) sum += v;
    const double mean = sum / static_cast<double>(n);
    if (n < 2) return {mean, kNaN, n};
    double squares = 0.0;
    for (double v : x) squares += (v - mean) * (v - mean);
    const double sd = std::sqrt(squares / static_cast<double>(n - 1));
    const boost::math::students_t t(static_cast<double>(n - 1));
    const double t975 = boost::math::quantile(t, 0.975);
    return {mean, t975 * sd / std::sqrt(static_cast<double>(n)), n};
}

double median_of(std::vector<double> values) {
    values = finite_only(values);
    if (values.empty()) return kNaN;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double max_of(const std::vector<double>& values) {
    const std::vector<double> x = finite_only(values);
    if (x.empty()) return kNaN;
    return *std::max_element(x.begin(), x.end());
}

}  // namespace estbench

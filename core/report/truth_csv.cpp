#include "report/truth_csv.hpp"

#include "report/estimates_csv.hpp"

#include <stdexcept>

namespace estbench {

void write_truth_csv(const std::filesystem::path& file, const KinematicSeries& truth) {
    if (truth.has_variances()) throw std::invalid_argument("truth: a simulated truth has no variances");
    write_estimates_csv(file, truth);
}

}  // namespace estbench

#include "scoring/scoring_truth.hpp"

#include "scoring/scores.hpp"

#include <exception>

namespace estbench {

namespace {

TruthInterpolator checked_interpolator(const KinematicSeries& truth) {
    try {
        return TruthInterpolator(truth);
    } catch (const TruthInterpolationError& e) {
        throw ScoringError(std::string("truth: ") + e.what());
    }
}

}  // namespace

ScoringTruth::ScoringTruth(const KinematicSeries& truth, const RestSettings& rest)
    : interpolator_(checked_interpolator(truth)),
      joints_(interpolator_.joint_count()),
      reports_(interpolator_.report_count()),
      rows_{truth.position_rad.data.data(), truth.velocity_rad_s.data.data(),
            truth.acceleration_rad_s2.data.data()},
      columns_(3 * joints_ * reports_),
      rest_settings_(rest) {
    for (int r = 0; r < 3; ++r) {
        const double* rows = rows_[r];
        for (std::size_t j = 0; j < joints_; ++j) {
            double* out = columns_.data() + (static_cast<std::size_t>(r) * joints_ + j) * reports_;
            for (std::size_t i = 0; i < reports_; ++i) out[i] = rows[i * joints_ + j];
        }
    }
    for (std::size_t j = 0; j < joints_; ++j) rest_.push_back(estbench::rest_intervals(truth, j, rest));
}

std::unique_ptr<ScoringTruth> prepare_scoring_truth(const KinematicSeries& truth) {
    try {
        return std::make_unique<ScoringTruth>(truth);
    } catch (const std::exception&) {  // as a truth that cannot be interpolated
        return nullptr;
    }
}

std::vector<RestInterval> ScoringTruth::rest_intervals(std::size_t joint,
                                                       const RestSettings& settings) const {
    if (settings == rest_settings_ && joint < rest_.size()) return rest_[joint];
    return estbench::rest_intervals(series(), joint, settings);
}

}  // namespace estbench

#include "scoring/scoring_truth.hpp"

#include "scoring/scores.hpp"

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
      q_(truth.position_rad.data.data()),
      qd_(truth.velocity_rad_s.data.data()),
      qdd_(truth.acceleration_rad_s2.data.data()),
      rest_settings_(rest) {
    for (std::size_t j = 0; j < joints_; ++j) rest_.push_back(estbench::rest_intervals(truth, j, rest));
}

std::vector<RestInterval> ScoringTruth::rest_intervals(std::size_t joint,
                                                       const RestSettings& settings) const {
    if (settings == rest_settings_ && joint < rest_.size()) return rest_[joint];
    return estbench::rest_intervals(series(), joint, settings);
}

}  // namespace estbench

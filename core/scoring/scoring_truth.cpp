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

ScoringTruth::ScoringTruth(const KinematicSeries& truth)
    : interpolator_(checked_interpolator(truth)),
      joints_(interpolator_.joint_count()),
      q_(truth.position_rad.data.data()),
      qd_(truth.velocity_rad_s.data.data()),
      qdd_(truth.acceleration_rad_s2.data.data()) {}

}  // namespace estbench

// Estimates are made at the stamps the estimator was given; they are scored against the truth
// at the instants the samples were really taken (docs/metrics.md, "Stamps").
#pragma once

#include "series/kinematic_series.hpp"

namespace estbench {

// Sets each estimate's time to its sample's true instant when the log has them
// (PositionLog::sample_time_s); leaves the estimates unchanged otherwise. Estimate k belongs
// to sample k (one estimate per sample, in order, as run_estimator gives them). Throws
// std::invalid_argument when there are more estimates than samples or an estimate's time is
// not its sample's stamp.
void move_estimates_to_sample_instants(KinematicSeries& estimates, const PositionLog& log);

}  // namespace estbench

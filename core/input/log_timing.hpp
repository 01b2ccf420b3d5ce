// Timing facts about a log that the host tells an estimator, e.g. its nominal sample period.
#pragma once

#include "series/kinematic_series.hpp"

#include <optional>

namespace estbench {

// The median of the time steps t[k] - t[k-1] (s): the nominal period of a log whose steps
// jitter or have gaps, as long as fewer than half the steps are gaps. nullopt below 2 samples.
// Rounded to the digits its times can resolve (a step's error is about 4 ulp of the largest
// time), so that a log written in decimal seconds gives the period it was written with:
// 0.02 s, not the 0.020000000000000018 s that one floating-point difference gives.
std::optional<double> median_time_step_s(const PositionLog& log);

}  // namespace estbench

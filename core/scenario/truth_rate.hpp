// The dense truth rate that serves a sampling rate exactly: every sample instant k / rate_hz
// is then a truth report time (n k / truth_rate with n a whole number), so no interpolation is
// needed for a sensor without jitter.
#pragma once

namespace estbench {

// The smallest whole multiple of sample_rate_hz that is at least minimum_truth_rate_hz
// (sample_rate_hz itself when it is already that fast). Throws std::invalid_argument unless
// both rates are positive and finite.
double dense_truth_rate_hz(double sample_rate_hz, double minimum_truth_rate_hz = 10000.0);

}  // namespace estbench

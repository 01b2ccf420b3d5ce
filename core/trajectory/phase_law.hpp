// The phase phi(t) of an oscillation, with its exact derivatives: a constant frequency
// (sinusoid), or a frequency swept from f0 to f1 over sweep_s (chirp).
//   constant:     phi = phi0 + 2 pi f0 t
//   linear:       phi = phi0 + 2 pi (f0 t + (f1 - f0) t^2 / (2 sweep_s))
//   exponential:  phi = phi0 + 2 pi f0 sweep_s / ln k (k^(t / sweep_s) - 1),  k = f1 / f0
// The instantaneous frequency phi' / (2 pi) is f0 at t = 0 and f1 at t = sweep_s.
#pragma once

#include "trajectory/minimum_jerk.hpp"

namespace estbench {

enum class FrequencySweep { constant, linear, exponential };

struct PhaseLaw {
    FrequencySweep sweep = FrequencySweep::constant;
    double start_frequency_hz = 0.0;  // f0 (the only frequency when constant)
    double end_frequency_hz = 0.0;    // f1 (ignored when constant)
    double sweep_s = 0.0;             // time to go from f0 to f1 (> 0 for a chirp)
    double phase_rad = 0.0;           // phi0

    // phi (rad), phi' (rad/s) and phi'' (rad/s^2) at t_s.
    ScalarMotion evaluate(double t_s) const;
    // The instantaneous frequency phi'(t) / (2 pi), in Hz.
    double frequency_hz(double t_s) const;
};

// A constant-frequency law; a linear or exponential sweep. Throws TrajectoryError on a
// negative frequency, a non-positive sweep time, or an exponential sweep from or to 0 Hz.
PhaseLaw constant_phase_law(double frequency_hz, double phase_rad);
PhaseLaw chirp_phase_law(FrequencySweep sweep, double start_frequency_hz, double end_frequency_hz,
                         double sweep_s, double phase_rad);

}  // namespace estbench

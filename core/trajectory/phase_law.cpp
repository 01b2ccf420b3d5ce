#include "trajectory/phase_law.hpp"

#include "trajectory/trajectory_error.hpp"

#include <cmath>

namespace estbench {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

ScalarMotion PhaseLaw::evaluate(double t_s) const {
    ScalarMotion phi;
    switch (sweep) {
    case FrequencySweep::constant:
        phi.position = phase_rad + kTwoPi * start_frequency_hz * t_s;
        phi.velocity = kTwoPi * start_frequency_hz;
        phi.acceleration = 0.0;
        break;
    case FrequencySweep::linear: {
        const double rate_hz_per_s = (end_frequency_hz - start_frequency_hz) / sweep_s;
        phi.position =
            phase_rad + kTwoPi * (start_frequency_hz * t_s + 0.5 * rate_hz_per_s * t_s * t_s);
        phi.velocity = kTwoPi * (start_frequency_hz + rate_hz_per_s * t_s);
        phi.acceleration = kTwoPi * rate_hz_per_s;
        break;
    }
    case FrequencySweep::exponential: {
        const double log_ratio = std::log(end_frequency_hz / start_frequency_hz);
        if (log_ratio == 0.0) return constant_phase_law(start_frequency_hz, phase_rad).evaluate(t_s);
        const double growth = std::exp(log_ratio * t_s / sweep_s);  // k^(t / sweep_s)
        phi.position = phase_rad + kTwoPi * start_frequency_hz * sweep_s / log_ratio * (growth - 1.0);
        phi.velocity = kTwoPi * start_frequency_hz * growth;
        phi.acceleration = phi.velocity * log_ratio / sweep_s;
        break;
    }
    }
    return phi;
}

double PhaseLaw::frequency_hz(double t_s) const { return evaluate(t_s).velocity / kTwoPi; }

PhaseLaw constant_phase_law(double frequency_hz, double phase_rad) {
    if (!(frequency_hz >= 0.0) || !std::isfinite(frequency_hz))
        throw TrajectoryError("oscillation frequency must be finite and >= 0 Hz");
    PhaseLaw law;
    law.sweep = FrequencySweep::constant;
    law.start_frequency_hz = frequency_hz;
    law.end_frequency_hz = frequency_hz;
    law.phase_rad = phase_rad;
    return law;
}

PhaseLaw chirp_phase_law(FrequencySweep sweep, double start_frequency_hz, double end_frequency_hz,
                         double sweep_s, double phase_rad) {
    if (sweep == FrequencySweep::constant) return constant_phase_law(start_frequency_hz, phase_rad);
    if (!(start_frequency_hz >= 0.0) || !(end_frequency_hz >= 0.0) ||
        !std::isfinite(start_frequency_hz) || !std::isfinite(end_frequency_hz))
        throw TrajectoryError("chirp frequencies must be finite and >= 0 Hz");
    if (!(sweep_s > 0.0) || !std::isfinite(sweep_s))
        throw TrajectoryError("chirp sweep time must be positive and finite");
    if (sweep == FrequencySweep::exponential && (start_frequency_hz == 0.0 || end_frequency_hz == 0.0))
        throw TrajectoryError("an exponential chirp cannot start or end at 0 Hz");
    PhaseLaw law;
    law.sweep = sweep;
    law.start_frequency_hz = start_frequency_hz;
    law.end_frequency_hz = end_frequency_hz;
    law.sweep_s = sweep_s;
    law.phase_rad = phase_rad;
    return law;
}

}  // namespace estbench

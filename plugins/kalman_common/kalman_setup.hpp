// What every member of the Kalman family reads from its Setup: R from the sensor or the
// parameter, the noise model, Q's parameters and P0. Throws std::invalid_argument with a
// message naming the plugin and the parameter.
#pragma once

#include "kalman_model.hpp"

#include <estbench/estimator.hpp>

#include <sstream>
#include <stdexcept>
#include <string>

namespace estbench::kalman {

inline std::string number(double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

// R: the parameter r when set; else the sensor's noise variance plus the quantization's s^2/12.
// The noise variance: sigma^2 for Gaussian noise (ABI 1.1's noise_std_rad); d^2/3 for uniform
// noise on [-d, d], computed from the bound as the 3-state filter always did (so its R stays
// bit for bit the same), or sigma^2 when only the standard deviation is known; 0 for a sensor
// that says it has no noise (quantization only); and, from a host that does not say the kind
// (ABI 1.0), d^2/3 from the bound as before.
inline double measurement_variance(const Setup& setup, const std::string& id) {
    const double set = setup.parameter("r");
    if (set > 0.0) return set;
    const SensorInfo& sensor = setup.sensor();
    double noise = 0.0;
    switch (sensor.noise_kind) {
        case NoiseKind::Gaussian:
            if (!sensor.noise_std_rad)
                throw std::invalid_argument(id + ": the sensor's noise is Gaussian but its "
                                                 "standard deviation is unknown; set r=<rad^2>");
            noise = *sensor.noise_std_rad * *sensor.noise_std_rad;
            break;
        case NoiseKind::None:
            noise = 0.0;
            break;
        case NoiseKind::Uniform:
            if (!sensor.noise_bound_rad && sensor.noise_std_rad) {
                noise = *sensor.noise_std_rad * *sensor.noise_std_rad;
                break;
            }
            [[fallthrough]];
        case NoiseKind::Unknown:
        default:
            if (!sensor.noise_bound_rad && !sensor.quantization_step_rad)
                throw std::invalid_argument(
                    id + ": no measurement variance: r = 0 and the sensor declares no noise "
                         "bound; set r=<rad^2> (e.g. --set r=0.000225) or give the sensor's "
                         "noise bound (--noise-bound)");
            const double d = sensor.noise_bound_rad.value_or(0.0);
            noise = d * d / 3.0;
    }
    const double s = sensor.quantization_step_rad.value_or(0.0);
    const double r = noise + s * s / 12.0;
    if (!(r > 0.0))
        throw std::invalid_argument(
            id + ": the sensor declares no noise and no quantization, so R would be 0; set "
                 "r=<rad^2>");
    return r;
}

inline NoiseModel noise_model(const Setup& setup, const std::string& id) {
    const double value = setup.parameter("noise_model");
    if (value != 0.0 && value != 1.0)
        throw std::invalid_argument(id + ": noise_model must be 0 (per-step) or 1 (continuous "
                                         "white noise), got " + number(value));
    return static_cast<NoiseModel>(static_cast<int>(value));
}

inline bool switch_parameter(const Setup& setup, const std::string& id, const char* name) {
    const double value = setup.parameter(name);
    if (value != 0.0 && value != 1.0)
        throw std::invalid_argument(id + ": " + name + " must be 0 or 1, got " + number(value));
    return value == 1.0;
}

// P0 = diag(R, initial_velocity_std^2 [, initial_acceleration_std^2 [, initial_jerk_std^2]]).
template <int N>
Matrix<N> initial_covariance(const Setup& setup, double r) {
    static constexpr const char* names[] = {"initial_velocity_std", "initial_acceleration_std",
                                            "initial_jerk_std"};
    Vector<N> diagonal;
    diagonal[0] = r;
    for (int i = 1; i < N; ++i) {
        const double sigma = setup.parameter(names[i - 1]);
        diagonal[i] = sigma * sigma;
    }
    return diagonal.asDiagonal();
}

template <int N>
ProcessNoise<N> process_noise(const Setup& setup, const std::string& id) {
    ProcessNoise<N> noise;
    noise.model = noise_model(setup, id);
    noise.q = setup.parameter("q");
    noise.q_c = setup.parameter("q_c");
    noise.nominal_period_s = setup.nominal_period_s();
    return noise;
}

}  // namespace estbench::kalman

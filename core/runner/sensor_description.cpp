#include "runner/sensor_description.hpp"

#include <cmath>

namespace estbench {

SensorDescription describe_sensor(const SensorModel& sensor) {
    SensorDescription description;
    description.noise_bound_rad = sensor.declared_noise_bound_rad();
    description.quantization_step_rad = sensor.declared_quantization_step_rad();
    switch (sensor.noise) {
        case NoiseKind::none:
            description.noise_kind = ESTBENCH_NOISE_NONE;
            description.noise_std_rad = 0.0;
            break;
        case NoiseKind::uniform:  // uniform on [-d, d]: variance d^2 / 3
            description.noise_kind = ESTBENCH_NOISE_UNIFORM;
            description.noise_std_rad = sensor.noise_bound_rad / std::sqrt(3.0);
            break;
        case NoiseKind::gaussian:
            description.noise_kind = ESTBENCH_NOISE_GAUSSIAN;
            description.noise_std_rad = sensor.noise_sigma_rad;
            break;
    }
    return description;
}

}  // namespace estbench

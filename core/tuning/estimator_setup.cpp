#include "tuning/estimator_setup.hpp"

#include <algorithm>

namespace estbench {

EstimatorSetup tuning_estimator_setup(const PositionLog& log, double rate_hz,
                                      const SensorModel& sensor,
                                      const std::vector<double>& parameter_values) {
    EstimatorSetup setup;
    setup.joint_count = log.joint_count();
    setup.nominal_period_s = 1.0 / rate_hz;
    setup.sensor.noise_bound_rad = sensor.declared_noise_bound_rad();
    setup.sensor.quantization_step_rad = sensor.declared_quantization_step_rad();
    setup.parameter_values = parameter_values;
    return setup;
}

double scoring_start_s(const PluginLibrary& library, double matrix_warmup_s, double first_sample_s) {
    const double own = plugin_warmup_s(library);
    return own > 0.0 ? std::max(matrix_warmup_s, first_sample_s + own) : matrix_warmup_s;
}

}  // namespace estbench

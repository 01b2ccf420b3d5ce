#include "tuning/estimator_setup.hpp"

#include "runner/sensor_description.hpp"
#include "scoring/warmup_start.hpp"

namespace estbench {

EstimatorSetup tuning_estimator_setup(const PositionLog& log, double rate_hz,
                                      const SensorModel& sensor,
                                      const std::vector<double>& parameter_values) {
    EstimatorSetup setup;
    setup.joint_count = log.joint_count();
    setup.nominal_period_s = 1.0 / rate_hz;
    setup.sensor = describe_sensor(sensor);
    setup.parameter_values = parameter_values;
    return setup;
}

double tuning_scoring_start_s(const PluginLibrary& library, double matrix_warmup_s, double first_sample_s) {
    return scoring_start_s(matrix_warmup_s, first_sample_s, library.info().warmup_s);
}

}  // namespace estbench

// What an estimator is told about a sensor model (its create args): the noise bound d (uniform:
// d; gaussian: 3 sigma), the quantization step (the largest, if per joint), and, since ABI 1.1,
// the noise's kind and standard deviation (none: 0; uniform: d / sqrt(3); gaussian: sigma).
#pragma once

#include "plugin_host/estimator_instance.hpp"
#include "sensor/sensor_model.hpp"

namespace estbench {

SensorDescription describe_sensor(const SensorModel& sensor);

}  // namespace estbench

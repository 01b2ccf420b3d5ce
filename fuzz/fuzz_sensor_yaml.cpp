// Fuzzes the sensor-model YAML reader (parse_sensor_model), then validates the model for a
// six-joint robot at 100 Hz as the matrix planner does.
#include "fuzz_input.hpp"
#include "sensor/sensor_model.hpp"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const YAML::Node node = YAML::Load(std::string(estbench::fuzz::as_text(data, size)));
        const estbench::SensorModel model = estbench::parse_sensor_model(node, "fuzz.yaml: sensors.s");
        estbench::validate_sensor_model(model, 6, 100.0);
    } catch (const std::exception&) {
    }
    return 0;
}

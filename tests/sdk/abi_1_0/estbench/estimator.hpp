// estbench estimator SDK: write an estimator as an ordinary C++ class, export it with one macro.
//
//   #include <estbench/estimator.hpp>
//
//   class MyEstimator final : public estbench::Estimator {
//    public:
//     static estbench::EstimatorInfo info();                 // id, version, parameters, ...
//     explicit MyEstimator(const estbench::Setup& setup);    // joint count, period, sensor, parameters
//     void update(const estbench::Sample& sample, estbench::Estimate& estimate) override;
//   };
//   ESTBENCH_PLUGIN(MyEstimator)
//
// The macro defines the C entry point of estimator_abi.h. Any exception thrown by the
// constructor or by update() is caught at the boundary and reported to the host as an error
// with its message; it never unwinds into the host. See docs/writing-a-plugin.md.
#ifndef ESTBENCH_ESTIMATOR_HPP
#define ESTBENCH_ESTIMATOR_HPP

#include <estbench/estimator_abi.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace estbench {

// One tunable parameter, declared with its unit, default, inclusive range and one line of doc.
struct Parameter {
    std::string name;
    std::string unit;
    double default_value = 0.0;
    double min_value = -std::numeric_limits<double>::infinity();
    double max_value = std::numeric_limits<double>::infinity();
    std::string documentation;
};

// What an estimator says about itself. The host reads it before creating any instance.
struct EstimatorInfo {
    std::string id;           // [a-z0-9_]+
    std::string version;      // e.g. "1.0.0"
    std::string description;  // one line
    bool is_causal = true;    // estimates use only samples up to the current one
    bool reports_variance = false;
    std::uint32_t warmup_samples = 0;  // leading estimates the harness does not score
    std::vector<Parameter> parameters;
};

// The position sensor as far as the host knows it.
struct SensorInfo {
    std::optional<double> noise_bound_rad;        // |noise| <= d
    std::optional<double> quantization_step_rad;  // encoder step
};

// Everything an estimator is constructed with.
class Setup {
public:
    Setup(std::size_t joint_count, double nominal_period_s, SensorInfo sensor,
          std::vector<std::string> parameter_names, std::vector<double> parameter_values)
        : joint_count_(joint_count), nominal_period_s_(nominal_period_s), sensor_(sensor),
          names_(std::move(parameter_names)), values_(std::move(parameter_values)) {}

    std::size_t joint_count() const { return joint_count_; }
    double nominal_period_s() const { return nominal_period_s_; }
    const SensorInfo& sensor() const { return sensor_; }

    // The value of a declared parameter (already range-checked by the host).
    // Throws std::invalid_argument for a name the estimator did not declare.
    double parameter(std::string_view name) const {
        for (std::size_t i = 0; i < names_.size(); ++i)
            if (names_[i] == name) return values_[i];
        throw std::invalid_argument("unknown parameter '" + std::string(name) + "'");
    }

private:
    std::size_t joint_count_;
    double nominal_period_s_;
    SensorInfo sensor_;
    std::vector<std::string> names_;
    std::vector<double> values_;
};

// One measurement: time (s), joint positions (rad), and how many samples were lost before it.
struct Sample {
    double time_s = 0.0;
    std::span<const double> position_rad;
    std::uint32_t missed_samples = 0;
};

// Where update() writes its answer. Each span has joint_count elements; the variance spans are
// empty unless the estimator's info says reports_variance.
struct Estimate {
    std::span<double> position_rad;
    std::span<double> velocity_rad_s;
    std::span<double> acceleration_rad_s2;
    std::span<double> position_variance;
    std::span<double> velocity_variance;
    std::span<double> acceleration_variance;
};

// The one interface every estimator implements. An instance serves one run: the host creates
// a fresh one for every log, so no state leaks from one run into the next.
class Estimator {
public:
    virtual ~Estimator() = default;
    // Consume one sample (timestamps strictly increase) and estimate at sample.time_s.
    virtual void update(const Sample& sample, Estimate& estimate) = 0;
};

namespace detail {

inline void write_error(char* buffer, std::size_t capacity, const char* message) noexcept {
    if (buffer == nullptr || capacity == 0) return;
    std::strncpy(buffer, message, capacity - 1);
    buffer[capacity - 1] = '\0';
}

inline std::optional<double> known(double value) {
    return std::isnan(value) ? std::nullopt : std::optional<double>(value);
}

inline std::span<double> span_or_empty(double* data, std::size_t n) {
    return data == nullptr ? std::span<double>() : std::span<double>(data, n);
}

// Owns the strings the C descriptor points into; one per plugin class, built on first use.
template <class EstimatorClass>
struct Registration {
    EstimatorInfo info;
    std::vector<estbench_parameter_info> parameters;
    std::vector<std::string> parameter_names;
    estbench_descriptor descriptor{};

    static const Registration& get() {
        static const Registration instance;
        return instance;
    }

    struct Instance {
        EstimatorClass estimator;
        std::size_t joint_count;
    };

    static estbench_status create(const estbench_create_args* args, void** instance, char* error,
                                  std::size_t error_capacity) noexcept {
        try {
            const Registration& self = get();
            if (args == nullptr || instance == nullptr) throw std::invalid_argument("null argument");
            if (args->parameter_count != self.parameters.size())
                throw std::invalid_argument("expected " + std::to_string(self.parameters.size()) +
                                            " parameter values, got " +
                                            std::to_string(args->parameter_count));
            std::vector<double> values(args->parameter_values,
                                       args->parameter_values + args->parameter_count);
            SensorInfo sensor{known(args->sensor.noise_bound_rad),
                              known(args->sensor.quantization_step_rad)};
            Setup setup(args->joint_count, args->nominal_period_s, sensor, self.parameter_names,
                        std::move(values));
            *instance = new Instance{EstimatorClass(setup), args->joint_count};
            return ESTBENCH_STATUS_OK;
        } catch (const std::exception& e) {
            write_error(error, error_capacity, e.what());
        } catch (...) {
            write_error(error, error_capacity, "unknown exception in create");
        }
        return ESTBENCH_STATUS_ERROR;
    }

    static estbench_status update(void* instance, const estbench_sample* sample,
                                  estbench_estimate* estimate, char* error,
                                  std::size_t error_capacity) noexcept {
        try {
            auto* self = static_cast<Instance*>(instance);
            const std::size_t n = self->joint_count;
            Sample in{sample->time_s, std::span<const double>(sample->position_rad, n),
                      sample->missed_samples};
            Estimate out{span_or_empty(estimate->position_rad, n),
                         span_or_empty(estimate->velocity_rad_s, n),
                         span_or_empty(estimate->acceleration_rad_s2, n),
                         span_or_empty(estimate->position_variance, n),
                         span_or_empty(estimate->velocity_variance, n),
                         span_or_empty(estimate->acceleration_variance, n)};
            self->estimator.update(in, out);
            return ESTBENCH_STATUS_OK;
        } catch (const std::exception& e) {
            write_error(error, error_capacity, e.what());
        } catch (...) {
            write_error(error, error_capacity, "unknown exception in update");
        }
        return ESTBENCH_STATUS_ERROR;
    }

    static void destroy(void* instance) noexcept { delete static_cast<Instance*>(instance); }

private:
    Registration() : info(EstimatorClass::info()) {
        for (const Parameter& p : info.parameters) {
            parameter_names.push_back(p.name);
            parameters.push_back({p.name.c_str(), p.unit.c_str(), p.default_value, p.min_value,
                                  p.max_value, p.documentation.c_str()});
        }
        descriptor.abi_version_major = ESTBENCH_ABI_VERSION_MAJOR;
        descriptor.abi_version_minor = ESTBENCH_ABI_VERSION_MINOR;
        descriptor.struct_size = sizeof(estbench_descriptor);
        descriptor.id = info.id.c_str();
        descriptor.version = info.version.c_str();
        descriptor.description = info.description.c_str();
        descriptor.is_causal = info.is_causal ? 1 : 0;
        descriptor.reports_variance = info.reports_variance ? 1 : 0;
        descriptor.warmup_samples = info.warmup_samples;
        descriptor.parameter_count = static_cast<std::uint32_t>(parameters.size());
        descriptor.parameters = parameters.empty() ? nullptr : parameters.data();
        descriptor.create = &Registration::create;
        descriptor.update = &Registration::update;
        descriptor.destroy = &Registration::destroy;
    }
};

}  // namespace detail
}  // namespace estbench

#if defined(_WIN32)
#define ESTBENCH_PLUGIN_EXPORT __declspec(dllexport)
#else
#define ESTBENCH_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

// Export EstimatorClass as this library's estimator. Use once per plugin library.
// info() is evaluated on first load; if it throws, the entry point returns NULL and the host
// refuses the library with a message.
#define ESTBENCH_PLUGIN(EstimatorClass)                                                      \
    extern "C" ESTBENCH_PLUGIN_EXPORT const estbench_descriptor* estbench_plugin_descriptor( \
        void) {                                                                              \
        try {                                                                                \
            return &::estbench::detail::Registration<EstimatorClass>::get().descriptor;      \
        } catch (...) {                                                                      \
            return nullptr;                                                                  \
        }                                                                                    \
    }

#endif  // ESTBENCH_ESTIMATOR_HPP

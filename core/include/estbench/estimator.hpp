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
// An estimator that needs the whole log (a smoother, a centred filter) derives from
// estbench::LogEstimator instead and implements
//     void estimate_log(const estbench::Log& log, estbench::LogEstimate& estimate) override;
// the host then calls it once per log; its is_causal is forced to false.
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
#include <type_traits>
#include <vector>

namespace estbench {

// How a tuner may search one parameter (ABI 1.1). Fixed: not tuned by default.
enum class TuningScale : std::uint32_t {
    Fixed = ESTBENCH_TUNING_FIXED,
    Linear = ESTBENCH_TUNING_LINEAR,
    Log = ESTBENCH_TUNING_LOG,         // searched on log10(value); low > 0
    Integer = ESTBENCH_TUNING_INTEGER  // linear, rounded to an integer
};

// The search range of one parameter, inside its [min_value, max_value].
struct Tuning {
    TuningScale scale = TuningScale::Fixed;
    double low = 0.0;
    double high = 0.0;

    static Tuning fixed() { return {}; }
    static Tuning linear(double low, double high) { return {TuningScale::Linear, low, high}; }
    static Tuning log(double low, double high) { return {TuningScale::Log, low, high}; }
    static Tuning integer(double low, double high) { return {TuningScale::Integer, low, high}; }
};

// One tunable parameter, declared with its unit, default, inclusive range and one line of doc.
struct Parameter {
    std::string name;
    std::string unit;
    double default_value = 0.0;
    double min_value = -std::numeric_limits<double>::infinity();
    double max_value = std::numeric_limits<double>::infinity();
    std::string documentation;
    Tuning tuning{};  // ABI 1.1: how a tuner may search it; Fixed by default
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
    double warmup_s = 0.0;  // ABI 1.1: estimates before (first time + warmup_s) are not scored,
                            // on top of warmup_samples
};

// What kind of noise the sensor adds to each position (ABI 1.1).
enum class NoiseKind : std::uint32_t {
    Unknown = ESTBENCH_NOISE_UNKNOWN,
    None = ESTBENCH_NOISE_NONE,        // no noise: quantization only
    Uniform = ESTBENCH_NOISE_UNIFORM,  // uniform on [-noise_bound_rad, +noise_bound_rad]
    Gaussian = ESTBENCH_NOISE_GAUSSIAN // zero-mean normal, standard deviation noise_std_rad
};

// The position sensor as far as the host knows it.
// From a 1.0 host noise_kind is Unknown and noise_std_rad empty.
struct SensorInfo {
    std::optional<double> noise_bound_rad;        // |noise| <= d
    std::optional<double> quantization_step_rad;  // encoder step
    NoiseKind noise_kind = NoiseKind::Unknown;    // ABI 1.1
    std::optional<double> noise_std_rad{};        // ABI 1.1: std of the noise alone (not quantization)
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

// The one interface every sample-by-sample estimator implements. An instance serves one run:
// the host creates a fresh one for every log, so no state leaks from one run into the next.
class Estimator {
public:
    virtual ~Estimator() = default;
    // Consume one sample (timestamps strictly increase) and estimate at sample.time_s.
    virtual void update(const Sample& sample, Estimate& estimate) = 0;
};

// A whole log (ABI 1.1), read-only. Arrays are sample-major: joint j of sample i is at
// [i * joint_count() + j].
class Log {
public:
    Log(std::size_t sample_count, std::size_t joint_count, const double* time_s,
        const double* position_rad, const std::uint32_t* missed_samples)
        : sample_count_(sample_count), joint_count_(joint_count), time_s_(time_s),
          position_rad_(position_rad), missed_samples_(missed_samples) {}

    std::size_t sample_count() const { return sample_count_; }
    std::size_t joint_count() const { return joint_count_; }
    double time_s(std::size_t i) const { return time_s_[i]; }  // strictly increasing
    double position_rad(std::size_t i, std::size_t j) const {
        return position_rad_[i * joint_count_ + j];
    }
    // Samples known to be lost just before sample i (0 when none or unknown).
    std::uint32_t missed_samples(std::size_t i) const { return missed_samples_[i]; }

    std::span<const double> times_s() const { return {time_s_, sample_count_}; }
    std::span<const double> positions_rad() const {  // all samples, sample-major
        return {position_rad_, sample_count_ * joint_count_};
    }
    std::span<const std::uint32_t> missed() const { return {missed_samples_, sample_count_}; }

private:
    std::size_t sample_count_;
    std::size_t joint_count_;
    const double* time_s_;
    const double* position_rad_;
    const std::uint32_t* missed_samples_;
};

// Where estimate_log writes (ABI 1.1): one sample-major span of sample_count * joint_count per
// quantity; the variance spans are empty unless the estimator's info says reports_variance.
// The host fills every element with NaN first: an element left unwritten counts as invalid.
struct LogEstimate {
    std::size_t joint_count = 0;
    std::span<double> position_rad;
    std::span<double> velocity_rad_s;
    std::span<double> acceleration_rad_s2;
    std::span<double> position_variance;
    std::span<double> velocity_variance;
    std::span<double> acceleration_variance;

    // The element of joint j at sample i in any of the spans.
    std::size_t index(std::size_t i, std::size_t j) const { return i * joint_count + j; }
};

// The interface of an estimator that needs the whole log (ABI 1.1): the host creates an
// instance for one log and calls estimate_log once. Such an estimator is never causal.
class LogEstimator {
public:
    virtual ~LogEstimator() = default;
    // Estimate at every sample time of the log.
    virtual void estimate_log(const Log& log, LogEstimate& estimate) = 0;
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
    static constexpr bool is_log_estimator = std::is_base_of_v<LogEstimator, EstimatorClass>;
    static_assert(is_log_estimator || std::is_base_of_v<Estimator, EstimatorClass>,
                  "an estbench plugin class derives from estbench::Estimator or "
                  "estbench::LogEstimator");

    EstimatorInfo info;
    std::vector<estbench_parameter_info> parameters;
    std::vector<estbench_tuning_range> tuning;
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
            if (ESTBENCH_CREATE_ARGS_HAS_NOISE_STD(args)) {  // a 1.1 host
                const std::uint32_t kind = args->noise_kind;
                sensor.noise_kind = kind <= ESTBENCH_NOISE_GAUSSIAN ? static_cast<NoiseKind>(kind)
                                                                    : NoiseKind::Unknown;
                sensor.noise_std_rad = known(args->noise_std_rad);
            }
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
        if constexpr (is_log_estimator) {
            // Only a host older than ABI 1.1 calls update on a log estimator.
            (void)instance, (void)sample, (void)estimate;
            write_error(error, error_capacity,
                        "this estimator needs the whole log (ABI 1.1 estimate_log); the host "
                        "only feeds samples one by one");
            return ESTBENCH_STATUS_ERROR;
        } else {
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
    }

    static estbench_status estimate_log(void* instance, const estbench_log_view* log,
                                        estbench_log_estimate* estimate, char* error,
                                        std::size_t error_capacity) noexcept {
        if constexpr (is_log_estimator) {
            try {
                auto* self = static_cast<Instance*>(instance);
                const std::size_t n = self->joint_count;
                const std::size_t m = log->sample_count;
                Log in(m, n, log->time_s, log->position_rad, log->missed_samples);
                LogEstimate out{n,
                                span_or_empty(estimate->position_rad, m * n),
                                span_or_empty(estimate->velocity_rad_s, m * n),
                                span_or_empty(estimate->acceleration_rad_s2, m * n),
                                span_or_empty(estimate->position_variance, m * n),
                                span_or_empty(estimate->velocity_variance, m * n),
                                span_or_empty(estimate->acceleration_variance, m * n)};
                self->estimator.estimate_log(in, out);
                return ESTBENCH_STATUS_OK;
            } catch (const std::exception& e) {
                write_error(error, error_capacity, e.what());
            } catch (...) {
                write_error(error, error_capacity, "unknown exception in estimate_log");
            }
        } else {
            (void)instance, (void)log, (void)estimate;
            write_error(error, error_capacity, "not a log estimator");
        }
        return ESTBENCH_STATUS_ERROR;
    }

    static void destroy(void* instance) noexcept { delete static_cast<Instance*>(instance); }

private:
    Registration() : info(EstimatorClass::info()) {
        if constexpr (is_log_estimator) info.is_causal = false;  // it sees the whole log
        bool any_tuned = false;
        for (const Parameter& p : info.parameters) {
            parameter_names.push_back(p.name);
            parameters.push_back({p.name.c_str(), p.unit.c_str(), p.default_value, p.min_value,
                                  p.max_value, p.documentation.c_str()});
            tuning.push_back({static_cast<std::uint32_t>(p.tuning.scale), p.tuning.low,
                              p.tuning.high});
            any_tuned = any_tuned || p.tuning.scale != TuningScale::Fixed;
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
        descriptor.warmup_s = info.warmup_s;
        descriptor.tuning = any_tuned ? tuning.data() : nullptr;
        descriptor.estimate_log = is_log_estimator ? &Registration::estimate_log : nullptr;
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

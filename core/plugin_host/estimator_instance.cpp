#include "plugin_host/estimator_instance.hpp"

#include <charconv>
#include <exception>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace estbench {

namespace {
constexpr std::size_t kErrorCapacity = 1024;
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// The plugin's message, read only inside the buffer whatever the plugin wrote: the host
// passes capacity - 1 and keeps the last byte NUL, so an unterminated message is cut, not
// read past.
std::string message_of(std::vector<char>& error) {
    error.back() = '\0';
    std::string text(error.data());
    return text.empty() ? std::string("(the plugin gave no message)") : text;
}

// An exception that escaped a plugin's C function (the ABI forbids it), as a sentence.
std::string escaped_exception_text(const char* function) {
    try {
        throw;
    } catch (const std::exception& e) {
        return std::string("let a C++ exception escape its ") + function +
               " function (the C ABI forbids it): " + e.what();
    } catch (...) {
        return std::string("let an exception of unknown type escape its ") + function +
               " function (the C ABI forbids it)";
    }
}

// The shortest text that reads back as the same time: "0.25", not "0.250000".
std::string time_text(double time_s) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, time_s);
    return std::string(text, result.ptr);
}
}  // namespace

EstimatorInstance::EstimatorInstance(std::shared_ptr<const PluginLibrary> library,
                                     const EstimatorSetup& setup)
    : library_(std::move(library)), joint_count_(setup.joint_count),
      buffers_(6 * setup.joint_count, kUnknown), error_(kErrorCapacity, '\0') {
    if (joint_count_ == 0) throw PluginError("an estimator needs at least one joint");
    if (!(setup.nominal_period_s > 0.0) || !std::isfinite(setup.nominal_period_s))
        throw PluginError("the nominal sample period must be positive and finite");
    const std::size_t n = joint_count_;
    double* base = buffers_.data();
    const bool variances = info().reports_variance;
    blocks_ = {base, base + n, base + 2 * n, variances ? base + 3 * n : nullptr,
               variances ? base + 4 * n : nullptr, variances ? base + 5 * n : nullptr};
    auto block = [&](std::size_t i) { return std::span<const double>(base + i * n, n); };
    view_ = {block(0), block(1), block(2), {}, {}, {}};
    if (variances) {
        view_.position_variance = block(3);
        view_.velocity_variance = block(4);
        view_.acceleration_variance = block(5);
    }
    estbench_create_args args{};
    args.struct_size = sizeof(args);
    args.joint_count = static_cast<std::uint32_t>(joint_count_);
    args.nominal_period_s = setup.nominal_period_s;
    args.sensor.noise_bound_rad = setup.sensor.noise_bound_rad.value_or(kUnknown);
    args.sensor.quantization_step_rad = setup.sensor.quantization_step_rad.value_or(kUnknown);
    args.parameter_values = setup.parameter_values.data();
    args.parameter_count = static_cast<std::uint32_t>(setup.parameter_values.size());
    args.noise_kind = setup.sensor.noise_kind;
    args.noise_std_rad = setup.sensor.noise_std_rad.value_or(kUnknown);
    const estbench_descriptor& d = library_->descriptor();
    estbench_status status = ESTBENCH_STATUS_ERROR;
    try {
        status = d.create(&args, &handle_, error_.data(), error_.size() - 1);
    } catch (...) {
        handle_ = nullptr;
        throw PluginError("plugin '" + info().id + "' " + escaped_exception_text("create"));
    }
    if (status != ESTBENCH_STATUS_OK) {
        handle_ = nullptr;
        throw PluginError("plugin '" + info().id + "' failed to create an estimator: " +
                          message_of(error_));
    }
    if (handle_ == nullptr)
        throw PluginError("plugin '" + info().id +
                          "' reported success from create but gave no instance (NULL)");
}

EstimatorInstance::~EstimatorInstance() {
    if (handle_ == nullptr) return;
    try {
        library_->descriptor().destroy(handle_);
    } catch (...) {
        // Nothing to report to from a destructor; the instance is gone either way.
    }
}

EstimateView EstimatorInstance::update(double time_s, std::span<const double> position_rad,
                                       std::uint32_t missed_samples) {
    if (info().is_log_estimator)
        throw PluginError("plugin '" + info().id +
                          "' is a whole-log estimator (ABI 1.1 estimate_log): it cannot be fed "
                          "sample by sample");
    estbench_estimate out = blocks_;
    estbench_sample sample{time_s, position_rad.data(), missed_samples};
    error_[0] = '\0';
    estbench_status status = ESTBENCH_STATUS_ERROR;
    try {
        status = library_->descriptor().update(handle_, &sample, &out, error_.data(), error_.size() - 1);
    } catch (...) {
        throw PluginError("plugin '" + info().id + "' failed at t = " + time_text(time_s) + " s: it " +
                          escaped_exception_text("update"));
    }
    if (status != ESTBENCH_STATUS_OK)
        throw PluginError("plugin '" + info().id + "' failed at t = " + time_text(time_s) +
                          " s: " + message_of(error_));
    return view_;
}

LogEstimates LogEstimates::unwritten(std::size_t sample_count, std::size_t joint_count,
                                     bool variances) {
    const std::size_t size = sample_count * joint_count;
    LogEstimates out;
    for (std::vector<double>* v : {&out.position_rad, &out.velocity_rad_s, &out.acceleration_rad_s2})
        v->assign(size, kUnknown);
    if (variances)
        for (std::vector<double>* v :
             {&out.position_variance, &out.velocity_variance, &out.acceleration_variance})
            v->assign(size, kUnknown);
    return out;
}

void EstimatorInstance::estimate_log(std::span<const double> time_s,
                                     std::span<const double> position_rad,
                                     std::span<const std::uint32_t> missed_samples,
                                     LogEstimates& out) {
    const estbench_descriptor& d = library_->descriptor();
    if (!info().is_log_estimator)
        throw PluginError("plugin '" + info().id +
                          "' is a sample-by-sample estimator: it has no estimate_log");
    const std::size_t m = time_s.size(), size = m * joint_count_;
    const bool variances = info().reports_variance;
    const std::size_t variance_size = variances ? size : 0;
    if (m > UINT32_MAX || position_rad.size() != size || missed_samples.size() != m ||
        out.position_rad.size() != size || out.velocity_rad_s.size() != size ||
        out.acceleration_rad_s2.size() != size || out.position_variance.size() != variance_size ||
        out.velocity_variance.size() != variance_size ||
        out.acceleration_variance.size() != variance_size)
        throw std::invalid_argument("estimate_log: the log's and the outputs' sizes do not match "
                                    "its sample count and the estimator's joint count");
    const estbench_log_view log{static_cast<std::uint32_t>(m), time_s.data(), position_rad.data(),
                                missed_samples.data()};
    estbench_log_estimate estimate{out.position_rad.data(), out.velocity_rad_s.data(),
                                   out.acceleration_rad_s2.data(),
                                   variances ? out.position_variance.data() : nullptr,
                                   variances ? out.velocity_variance.data() : nullptr,
                                   variances ? out.acceleration_variance.data() : nullptr};
    error_[0] = '\0';
    estbench_status status = ESTBENCH_STATUS_ERROR;
    try {
        status = d.estimate_log(handle_, &log, &estimate, error_.data(), error_.size() - 1);
    } catch (...) {
        throw PluginError("plugin '" + info().id + "' failed on the whole log (" + std::to_string(m) +
                          " samples): it " + escaped_exception_text("estimate_log"));
    }
    if (status != ESTBENCH_STATUS_OK)
        throw PluginError("plugin '" + info().id + "' failed on the whole log (" +
                          std::to_string(m) + " samples): " + message_of(error_));
}

}  // namespace estbench

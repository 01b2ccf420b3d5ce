#include "estimation/run_estimator.hpp"

#include "plugin_host/output_bounds.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace estbench {

namespace {

void check_log(const EstimatorInstance& instance, const PositionLog& log) {
    if (log.joint_count() != instance.joint_count())
        throw std::invalid_argument("the log has " + std::to_string(log.joint_count()) +
                                    " joints but the estimator was created for " +
                                    std::to_string(instance.joint_count()));
    if (log.position_rad.data.size() != log.sample_count() * log.joint_count())
        throw std::invalid_argument("the log's position matrix does not match its time count");
    if (!log.missed_samples.empty() && log.missed_samples.size() != log.sample_count())
        throw std::invalid_argument("the log's missed_samples does not match its time count");
    for (std::size_t k = 1; k < log.sample_count(); ++k)
        if (!(log.time_s[k] > log.time_s[k - 1]))
            throw std::invalid_argument("the log's times do not strictly increase at sample " +
                                        std::to_string(k));
}

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

// Every value within its bound (|v| <= bound, which is false for NaN and infinities) and every
// variance >= 0: the one test each sample takes; find_invalid then says which value failed.
bool all_valid(const EstimateView& view) {
    constexpr double p = kMaxAbsPositionRad, w = kMaxAbsVelocityRadS, a = kMaxAbsAccelerationRadS2;
    const auto within = [](std::span<const double> values, double bound) {
        bool ok = true;
        for (double v : values) ok &= std::fabs(v) <= bound;
        return ok;
    };
    const auto variance_within = [](std::span<const double> values, double bound) {
        bool ok = true;
        for (double v : values) ok &= (v >= 0.0) & (v <= bound);
        return ok;
    };
    return within(view.position_rad, p) & within(view.velocity_rad_s, w) &
           within(view.acceleration_rad_s2, a) & variance_within(view.position_variance, p * p) &
           variance_within(view.velocity_variance, w * w) &
           variance_within(view.acceleration_variance, a * a);
}

// The first value that breaks the host's promise to its callers: finite estimates within
// their physical bounds (plugin_host/output_bounds.hpp), non-negative variances within the
// squares of those bounds.
std::optional<RunFailure> find_invalid(const EstimateView& view, std::size_t sample, double time_s) {
    if (all_valid(view)) return std::nullopt;
    struct Block {
        const char* quantity;
        std::span<const double> values;
        bool is_variance;
        double bound;  // |value| <= bound
    };
    constexpr double p = kMaxAbsPositionRad, w = kMaxAbsVelocityRadS, a = kMaxAbsAccelerationRadS2;
    const Block blocks[] = {{"position", view.position_rad, false, p},
                            {"velocity", view.velocity_rad_s, false, w},
                            {"acceleration", view.acceleration_rad_s2, false, a},
                            {"position_variance", view.position_variance, true, p * p},
                            {"velocity_variance", view.velocity_variance, true, w * w},
                            {"acceleration_variance", view.acceleration_variance, true, a * a}};
    for (const Block& block : blocks) {
        for (std::size_t j = 0; j < block.values.size(); ++j) {
            const double v = block.values[j];
            if (std::isfinite(v) && !(block.is_variance && v < 0.0) && std::fabs(v) <= block.bound)
                continue;
            const bool out_of_bounds = std::isfinite(v) && !(block.is_variance && v < 0.0);
            RunFailure failure;
            failure.kind = RunFailureKind::invalid_output;
            failure.sample_index = sample;
            failure.time_s = time_s;
            failure.joint = j;
            failure.quantity = block.quantity;
            failure.value = v;
            failure.message = "invalid output at sample " + std::to_string(sample) + " (t = " +
                              number_text(time_s) + " s): " + block.quantity + " of joint " +
                              std::to_string(j + 1) + " is " + number_text(v) +
                              (out_of_bounds ? ", beyond the physical bound " + number_text(block.bound)
                               : block.is_variance ? std::string(", expected a finite value >= 0")
                                                   : std::string(", expected a finite value"));
            return failure;
        }
    }
    return std::nullopt;
}

void append(JointMatrix& matrix, std::span<const double> values) {
    matrix.data.insert(matrix.data.end(), values.begin(), values.end());
}

// An empty series with the log's joints, room for every sample (and every variance, when the
// plugin reports them: growing those vectors would copy them and touch twice their pages).
EstimationRun empty_run(const PositionLog& log, const RunOptions& options, bool variances) {
    const std::size_t n = log.joint_count();
    const std::size_t samples = log.sample_count();
    EstimationRun run;
    KinematicSeries& out = run.estimates;
    out.joint_names = log.joint_names;
    for (JointMatrix* m : {&out.position_rad, &out.velocity_rad_s, &out.acceleration_rad_s2,
                           &out.position_variance, &out.velocity_variance,
                           &out.acceleration_variance})
        m->joint_count = n;
    out.time_s.reserve(samples);
    for (JointMatrix* m : {&out.velocity_rad_s, &out.acceleration_rad_s2}) m->data.reserve(samples * n);
    if (options.keep_positions) out.position_rad.data.reserve(samples * n);
    if (variances) {
        for (JointMatrix* m : {&out.velocity_variance, &out.acceleration_variance})
            m->data.reserve(samples * n);
        if (options.keep_positions) out.position_variance.data.reserve(samples * n);
    }
    if (options.measure_update_time) run.update_time_ns.reserve(samples);
    return run;
}

// Appends the estimate for sample k unless it is invalid; returns false (with run.failure set)
// when it is.
bool accept(EstimationRun& run, const EstimateView& view, std::size_t k, double t,
            const std::string& plugin_id, bool variances, const RunOptions& options) {
    if (auto invalid = find_invalid(view, k, t)) {
        invalid->message = "plugin '" + plugin_id + "': " + invalid->message;
        run.failure = std::move(invalid);
        return false;
    }
    KinematicSeries& out = run.estimates;
    out.time_s.push_back(t);
    if (options.keep_positions) append(out.position_rad, view.position_rad);
    append(out.velocity_rad_s, view.velocity_rad_s);
    append(out.acceleration_rad_s2, view.acceleration_rad_s2);
    if (variances) {
        if (options.keep_positions) append(out.position_variance, view.position_variance);
        append(out.velocity_variance, view.velocity_variance);
        append(out.acceleration_variance, view.acceleration_variance);
    }
    return true;
}

// ABI 1.1 log estimators: one timed estimate_log call, then the same per-sample checks.
EstimationRun run_log_estimator(EstimatorInstance& instance, const PositionLog& log,
                                const RunOptions& options) {
    const std::size_t n = log.joint_count();
    const std::size_t samples = log.sample_count();
    const bool variances = instance.info().reports_variance;
    EstimationRun run = empty_run(log, options, variances);
    if (samples == 0) return run;
    const std::vector<std::uint32_t> no_gaps(log.missed_samples.empty() ? samples : 0, 0);
    const std::span<const std::uint32_t> missed =
        log.missed_samples.empty() ? std::span<const std::uint32_t>(no_gaps)
                                   : std::span<const std::uint32_t>(log.missed_samples);
    LogEstimates result = LogEstimates::unwritten(samples, n, variances);
    try {
        // Only the plugin call is inside the timed region: buffers are allocated above.
        const auto start = std::chrono::steady_clock::now();
        instance.estimate_log(log.time_s, log.position_rad.data, missed, result);
        const auto stop = std::chrono::steady_clock::now();
        if (options.measure_update_time) {
            const std::int64_t ns =
                std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count();
            run.whole_log_time_ns = ns;
            run.update_time_ns.push_back(
                std::llround(static_cast<double>(ns) / static_cast<double>(samples)));
        }
    } catch (const PluginError& e) {
        RunFailure failure;
        failure.kind = RunFailureKind::plugin_error;
        failure.sample_index = 0;
        failure.time_s = log.time_s.front();
        failure.message = e.what();
        run.failure = std::move(failure);
        return run;
    }
    auto block = [&](const std::vector<double>& values, std::size_t k) {
        return values.empty() ? std::span<const double>()
                              : std::span<const double>(values.data() + k * n, n);
    };
    for (std::size_t k = 0; k < samples; ++k) {
        const EstimateView view{block(result.position_rad, k),
                                block(result.velocity_rad_s, k),
                                block(result.acceleration_rad_s2, k),
                                block(result.position_variance, k),
                                block(result.velocity_variance, k),
                                block(result.acceleration_variance, k)};
        if (!accept(run, view, k, log.time_s[k], instance.info().id, variances, options)) return run;
    }
    return run;
}

}  // namespace

std::string_view run_failure_kind_name(RunFailureKind kind) {
    return kind == RunFailureKind::invalid_output ? "invalid_output" : "plugin_error";
}

EstimationRun run_estimator(EstimatorInstance& instance, const PositionLog& log,
                            const RunOptions& options) {
    check_log(instance, log);
    if (instance.info().is_log_estimator) return run_log_estimator(instance, log, options);
    const std::size_t samples = log.sample_count();
    const bool variances = instance.info().reports_variance;
    EstimationRun run = empty_run(log, options, variances);

    for (std::size_t k = 0; k < samples; ++k) {
        const double t = log.time_s[k];
        const std::uint32_t missed = log.missed_samples.empty() ? 0 : log.missed_samples[k];
        EstimateView view;
        try {
            if (options.measure_update_time) {
                // Only the plugin call is inside the timed region: no allocation, no I/O.
                const auto start = std::chrono::steady_clock::now();
                view = instance.update(t, log.position_rad.row(k), missed);
                const auto stop = std::chrono::steady_clock::now();
                run.update_time_ns.push_back(
                    std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count());
            } else {
                view = instance.update(t, log.position_rad.row(k), missed);
            }
        } catch (const PluginError& e) {
            RunFailure failure;
            failure.kind = RunFailureKind::plugin_error;
            failure.sample_index = k;
            failure.time_s = t;
            failure.message = e.what();
            run.failure = std::move(failure);
            return run;
        }
        if (!accept(run, view, k, t, instance.info().id, variances, options)) return run;
    }
    return run;
}

}  // namespace estbench

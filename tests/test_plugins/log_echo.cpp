// Does not misbehave unless asked: an ABI 1.1 log estimator (whole log, one call) that echoes
// what the host gave it, so tests can check the log's layout, gaps and order.
//   position     = measured position
//   velocity     = sample index i + 1000 * joint index j
//   acceleration = missed_samples of the sample
//   variances    = time_s (position), joint count (velocity), sample count (acceleration)
// Parameters: nan_at >= 0 writes NaN as the velocity of joint 0 at that sample index;
// throw_now = 1 throws from estimate_log; skip_last = 1 leaves the last sample unwritten.
#include <estbench/estimator.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

class LogEcho final : public estbench::LogEstimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "log_echo";
        info.version = "1.1.0";
        info.description = "Test plugin: a log estimator that echoes its log";
        info.is_causal = true;  // the SDK must force this to false
        info.reports_variance = true;
        info.parameters = {
            {"nan_at", "", -1.0, -1.0, 1e9, "sample index whose velocity is NaN (-1: none)"},
            {"throw_now", "", 0.0, 0.0, 1.0, "1: estimate_log throws"},
            {"skip_last", "", 0.0, 0.0, 1.0, "1: the last sample is left unwritten"},
        };
        return info;
    }

    explicit LogEcho(const estbench::Setup& setup)
        : nan_at_(setup.parameter("nan_at")), throw_now_(setup.parameter("throw_now") != 0.0),
          skip_last_(setup.parameter("skip_last") != 0.0) {}

    void estimate_log(const estbench::Log& log, estbench::LogEstimate& out) override {
        if (throw_now_) throw std::runtime_error("log_echo was asked to throw");
        const std::size_t n = log.sample_count() - (skip_last_ ? 1 : 0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < log.joint_count(); ++j) {
                const std::size_t at = out.index(i, j);
                out.position_rad[at] = log.position_rad(i, j);
                out.velocity_rad_s[at] = static_cast<double>(i) + 1000.0 * static_cast<double>(j);
                if (j == 0 && static_cast<double>(i) == nan_at_)
                    out.velocity_rad_s[at] = std::numeric_limits<double>::quiet_NaN();
                out.acceleration_rad_s2[at] = log.missed_samples(i);
                out.position_variance[at] = log.time_s(i);
                out.velocity_variance[at] = static_cast<double>(log.joint_count());
                out.acceleration_variance[at] = static_cast<double>(log.sample_count());
            }
    }

private:
    double nan_at_;
    bool throw_now_;
    bool skip_last_;
};

}  // namespace

ESTBENCH_PLUGIN(LogEcho)

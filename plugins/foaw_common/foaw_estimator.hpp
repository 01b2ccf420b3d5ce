// The estimator shared by foaw_endfit and foaw_bestfit: parameters, sample intake, and the two
// FOAW passes per joint, parameterized by the window method (end-fit or best-fit).
//
//   velocity      v_k = slope of the window chosen on the positions, band d
//   acceleration  a_k = slope of the window chosen, by the same method and with the same
//                 cap, on the velocity estimates v_k, v_{k-1}, ... with band d_v: the
//                 acceleration_band parameter, or by default 2d/T (T the nominal period), the
//                 bound that errors within +-d put on every velocity estimate (a slope over a
//                 window of duration W >= T errs by at most 2d/W; the least-squares slope by
//                 less), as d bounds every position error
//   position      the measurement y_k
//
// Both passes use the last window_max + 1 received samples at their actual times. A gap
// (missed_samples > 0) is not special: the window then spans more time. With window_max_s > 0
// the cap is in seconds instead: window i is allowed while t_k - t_{k-i} <= window_max_s
// (window 1, the finite difference, always), and window_max is not used; the history then
// holds ceil(2 window_max_s / T) + 1 samples (T: the nominal period), so samples arriving at
// more than twice the nominal rate throughout a window shorten it to that many. Until two samples
// exist the velocity is 0, until three the acceleration is 0: the declared warm-up is 2.
#pragma once

#include "foaw_common/sample_history.hpp"
#include "foaw_common/window_choice.hpp"

#include <estbench/estimator.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench::foaw {

inline constexpr std::uint32_t kWarmupSamples = 2;
inline constexpr double kDefaultWindowMax = 16;
inline constexpr double kMaxWindowSamples = 1 << 20;  // history bound for window_max_s

// Parameters every FOAW plugin declares, in this order, before its own.
inline std::vector<Parameter> common_parameters() {
    return {
        {"band", "rad", 0.0, 0.0, 100.0,
         "band d of the window test (|noise| <= d); 0 = the sensor's noise bound plus half its "
         "quantization step"},
        {"window_max", "samples", kDefaultWindowMax, 1.0, 4096.0,
         "window cap n_max in intervals (a window holds samples y_k..y_{k-n}); velocity and "
         "acceleration alike"},
        {"acceleration_band", "rad/s", 0.0, 0.0, 1e6,
         "band of the acceleration FOAW on the velocity estimates; 0 = 2d/T, the bound on every "
         "velocity's error (T: nominal period)"},
        {"window_max_s", "s", 0.0, 0.0, 10.0,
         "window cap in seconds (t_k - t_{k-n} <= window_max_s, window 1 always allowed); 0 = "
         "the cap is window_max samples. When > 0, window_max is not used"},
    };
}

inline std::string format_number(double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

// A parameter that must hold a whole number (the host checked the range only).
inline long whole_parameter(const Setup& setup, const std::string& id, const char* name) {
    const double value = setup.parameter(name);
    if (value != std::floor(value))
        throw std::invalid_argument(id + ": parameter " + name + " must be a whole number, got " +
                                    format_number(value));
    return static_cast<long>(value);
}

// The band d: the parameter, or the sensor's error bound (noise bound + half a quantization
// step, the largest error of a rounded reading). Throws when neither is known or d is 0.
inline double resolve_band(const Setup& setup, const std::string& id) {
    const double set = setup.parameter("band");
    if (set > 0.0) return set;
    const SensorInfo& sensor = setup.sensor();
    if (!sensor.noise_bound_rad && !sensor.quantization_step_rad)
        throw std::invalid_argument(
            id + ": no band d: the sensor declares no noise bound and band = 0; set band=<rad> "
                 "(e.g. --set band=0.026) or give the sensor's noise bound (--noise-bound)");
    const double band = sensor.noise_bound_rad.value_or(0.0) +
                        0.5 * sensor.quantization_step_rad.value_or(0.0);
    if (!(band > 0.0))
        throw std::invalid_argument(id + ": the sensor declares a noise bound of 0 and no "
                                         "quantization, so the band d would be 0; set band=<rad>");
    return band;
}

// Method: { WindowChoice choose(const SeriesWindow&, double band) const; }
template <class Method>
class FoawEstimator : public Estimator {
public:
    FoawEstimator(const Setup& setup, const std::string& id, Method method)
        : id_(id), method_(method), band_(resolve_band(setup, id)),
          velocity_band_(setup.parameter("acceleration_band") > 0.0
                             ? setup.parameter("acceleration_band")
                             : 2.0 * band_ / setup.nominal_period_s()),
          window_max_s_(setup.parameter("window_max_s")),
          window_max_(window_max_s_ > 0.0
                          ? intervals_for_seconds(window_max_s_, setup.nominal_period_s(), id)
                          : static_cast<std::size_t>(whole_parameter(setup, id, "window_max"))),
          capacity_(window_max_ + 1), times_(capacity_), steps_(window_max_) {
        for (std::size_t j = 0; j < setup.joint_count(); ++j) {
            positions_.emplace_back(capacity_);
            velocities_.emplace_back(capacity_);
        }
    }

    void update(const Sample& sample, Estimate& estimate) override {
        check(sample);
        times_.push(sample.time_s);
        previous_time_s_ = sample.time_s;
        if (stored_ < capacity_) ++stored_;
        const std::size_t intervals = stored_ - 1;
        steps_.update(times_.newest_first(), intervals);
        if (intervals >= 1 && velocities_stored_ < capacity_) ++velocities_stored_;
        const std::size_t allowed = window_max_s_ > 0.0 ? intervals_within_cap(intervals) : intervals;

        for (std::size_t c = 0; c < positions_.size(); ++c) {
            const double y = sample.position_rad[c];
            positions_[c].push(y);
            estimate.position_rad[c] = y;
            double velocity = 0.0;
            double acceleration = 0.0;
            if (intervals >= 1) {
                const SeriesWindow position_window{positions_[c].newest_first(), steps_.dt(),
                                                   steps_.inv_dt(), std::min(intervals, allowed)};
                velocity = method_.choose(position_window, band_).slope;
                velocities_[c].push(velocity);
                if (velocities_stored_ >= 2) {
                    const SeriesWindow velocity_window{velocities_[c].newest_first(), steps_.dt(),
                                                       steps_.inv_dt(),
                                                       std::min(velocities_stored_ - 1, allowed)};
                    acceleration = method_.choose(velocity_window, velocity_band_).slope;
                }
            }
            estimate.velocity_rad_s[c] = velocity;
            estimate.acceleration_rad_s2[c] = acceleration;
        }
    }

private:
    // The history a cap of window_max_s seconds needs at twice the nominal rate.
    static std::size_t intervals_for_seconds(double window_max_s, double period_s,
                                             const std::string& id) {
        const double intervals = std::ceil(2.0 * window_max_s / period_s);
        if (!(period_s > 0.0) || !(intervals <= kMaxWindowSamples))
            throw std::invalid_argument(
                id + ": window_max_s = " + format_number(window_max_s) + " s at a nominal period of " +
                format_number(period_s) + " s needs a history of " + format_number(intervals) +
                " samples; at most " + format_number(kMaxWindowSamples) + " are allowed");
        return std::max<std::size_t>(1, static_cast<std::size_t>(intervals));
    }

    // The longest window (>= 1) of the `intervals` available within window_max_s: dt grows
    // with j, so a binary search.
    std::size_t intervals_within_cap(std::size_t intervals) const {
        if (intervals <= 1) return intervals;
        const double* dt = steps_.dt();
        const double* beyond = std::upper_bound(dt + 2, dt + intervals + 1, window_max_s_);
        return static_cast<std::size_t>(beyond - dt) - 1;
    }

    void check(const Sample& sample) const {
        if (stored_ > 0 && !(sample.time_s > previous_time_s_))
            throw std::invalid_argument(id_ + ": timestamps must strictly increase: t = " +
                                        format_number(sample.time_s) + " s after " +
                                        format_number(previous_time_s_) + " s");
        if (!std::isfinite(sample.time_s))
            throw std::invalid_argument(id_ + ": the timestamp is not finite");
        for (std::size_t c = 0; c < sample.position_rad.size(); ++c)
            if (!std::isfinite(sample.position_rad[c]))
                throw std::invalid_argument(id_ + ": the position of joint " +
                                            std::to_string(c + 1) + " is not finite at t = " +
                                            format_number(sample.time_s) + " s");
    }

    std::string id_;
    Method method_;
    double band_;                     // rad
    double velocity_band_;            // rad/s
    double window_max_s_;             // s; 0: the cap is window_max_ samples
    std::size_t window_max_;          // intervals
    std::size_t capacity_;            // samples kept: window_max + 1
    MirroredRing times_;              // s
    TimeSteps steps_;
    std::vector<MirroredRing> positions_;       // rad, per joint
    std::vector<MirroredRing> velocities_;      // rad/s, per joint
    std::size_t stored_ = 0;             // samples in the history
    std::size_t velocities_stored_ = 0;  // velocity estimates in the history
    double previous_time_s_ = 0.0;
};

}  // namespace estbench::foaw

// The Kalman family's Rauch-Tung-Striebel smoother (non-causal, the whole log at once through
// ABI 1.1's estimate_log): the same model, start and noise as kalman_cv / kalman / kalman_cj
// (order 2, 3 or 4), forward filter then backward pass (kalman_common/rts_smoother.hpp).
// Docs: docs/estimators/kalman_rts.md.
#include "kalman_common/kalman_setup.hpp"
#include "kalman_common/rts_smoother.hpp"

#include <estbench/estimator.hpp>

#include <stdexcept>
#include <string>

namespace {

using namespace estbench;

constexpr const char* kId = "kalman_rts";

class KalmanRtsSmoother final : public LogEstimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Rauch-Tung-Striebel smoother of the Kalman family (order 2, 3 or 4; non-causal, "
            "whole log); reports variances";
        info.is_causal = false;
        info.reports_variance = true;
        info.parameters = {
            {"order", "", 3.0, 2.0, 4.0,
             "states: 2 constant velocity, 3 constant acceleration (kalman), 4 constant jerk"},
            {"q", "(rad/s^(order-1))^2", 0.01, 0.0, 1e12,
             "noise_model 0: Q = diag(0, ..., q) per nominal step T (scaled by dt/T)",
             Tuning::log(1e-8, 1e8)},
            {"noise_model", "", 0.0, 0.0, 1.0,
             "0 = per-step Q = diag(0, ..., q); 1 = continuous white noise on the derivative of "
             "the highest state, density q_c"},
            {"q_c", "(rad/s^order)^2/Hz", 0.5, 0.0, 1e15,
             "noise_model 1: spectral density of the white noise"},
            {"r", "rad^2", 0.0, 0.0, 1e6,
             "measurement variance R; 0 = from the sensor: d^2/3 + step^2/12"},
            {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6,
             "standard deviation of the initial velocity (0) in P0"},
            {"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9,
             "order >= 3: standard deviation of the initial acceleration (0) in P0"},
            {"initial_jerk_std", "rad/s^3", 1000.0, 0.0, 1e12,
             "order 4: standard deviation of the initial jerk (0) in P0"},
        };
        return info;
    }

    explicit KalmanRtsSmoother(const Setup& setup)
        : order_(order(setup)), r_(kalman::measurement_variance(setup, kId)) {
        if (order_ == 2) setup2_ = {kalman::process_noise<2>(setup, kId),
                                    kalman::initial_covariance<2>(setup, r_)};
        if (order_ == 3) setup3_ = {kalman::process_noise<3>(setup, kId),
                                    kalman::initial_covariance<3>(setup, r_)};
        if (order_ == 4) setup4_ = {kalman::process_noise<4>(setup, kId),
                                    kalman::initial_covariance<4>(setup, r_)};
    }

    void estimate_log(const Log& log, LogEstimate& estimate) override {
        for (std::size_t i = 0; i < log.sample_count(); ++i) {
            if (!std::isfinite(log.time_s(i)) || (i > 0 && !(log.time_s(i) > log.time_s(i - 1))))
                throw std::invalid_argument(std::string(kId) + ": timestamps must be finite and "
                                            "strictly increase (sample " + std::to_string(i) +
                                            ", t = " + kalman::number(log.time_s(i)) + " s)");
            for (std::size_t j = 0; j < log.joint_count(); ++j)
                if (!std::isfinite(log.position_rad(i, j)))
                    throw std::invalid_argument(std::string(kId) + ": the position of joint " +
                                                std::to_string(j + 1) + " is not finite at t = " +
                                                kalman::number(log.time_s(i)) + " s");
        }
        const kalman::LogArrays in{log.sample_count(), log.joint_count(), log.times_s().data(),
                                   log.positions_rad().data()};
        auto pointer = [](std::span<double> s) { return s.empty() ? nullptr : s.data(); };
        const kalman::SmoothedArrays out{
            estimate.position_rad.data(),       estimate.velocity_rad_s.data(),
            estimate.acceleration_rad_s2.data(), pointer(estimate.position_variance),
            pointer(estimate.velocity_variance), pointer(estimate.acceleration_variance)};
        if (order_ == 2) kalman::rts_smooth<2>(in, setup2_.noise, r_, setup2_.p0, out);
        if (order_ == 3) kalman::rts_smooth<3>(in, setup3_.noise, r_, setup3_.p0, out);
        if (order_ == 4) kalman::rts_smooth<4>(in, setup4_.noise, r_, setup4_.p0, out);
    }

private:
    template <int N>
    struct ModelSetup {
        kalman::ProcessNoise<N> noise;
        kalman::Matrix<N> p0;
    };

    static int order(const Setup& setup) {
        const double value = setup.parameter("order");
        if (value != 2.0 && value != 3.0 && value != 4.0)
            throw std::invalid_argument(std::string(kId) + ": order must be 2, 3 or 4, got " +
                                        kalman::number(value));
        return static_cast<int>(value);
    }

    int order_;
    double r_;
    ModelSetup<2> setup2_{};
    ModelSetup<3> setup3_{};
    ModelSetup<4> setup4_{};
};

}  // namespace

ESTBENCH_PLUGIN(KalmanRtsSmoother)

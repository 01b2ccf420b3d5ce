// Levant's robust exact differentiator of second order per joint (position, velocity and
// acceleration from positions), implicitly discretized so that it does not chatter at any
// sampling rate: implicit_step.hpp. Parameter: L, the bound of |f'''| (rad/s^3).
// See docs/estimators/levant_differentiator.md.
#include "causal_common/sample_checks.hpp"
#include "implicit_step.hpp"

#include <estbench/estimator.hpp>

#include <vector>

namespace {

using namespace estbench;

constexpr const char* kId = "levant_differentiator";

class LevantDifferentiator final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Levant's second-order robust exact differentiator, implicit discretization with "
            "exact integrator-chain transition (no discretization chattering)";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = 3;
        info.parameters = {
            {"lipschitz_bound", "rad/s^3", 30.0, 1e-9, 1e12,
             "L: bound of the third derivative |f'''| of each joint's position",
             Tuning::log(1.0, 1e5)},
        };
        return info;
    }

    explicit LevantDifferentiator(const Setup& setup)
        : lipschitz_(setup.parameter("lipschitz_bound")), state_(setup.joint_count()) {}

    void update(const Sample& sample, Estimate& estimate) override {
        causal::check_sample(kId, sample, started_, previous_time_s_);
        const std::size_t joints = state_.size();
        if (!started_) {
            for (std::size_t c = 0; c < joints; ++c) state_[c] = {sample.position_rad[c], 0.0, 0.0};
            started_ = true;
        } else {
            const double tau = sample.time_s - previous_time_s_;
            for (std::size_t c = 0; c < joints; ++c)
                levant::step(state_[c], tau, sample.position_rad[c], lipschitz_);
        }
        previous_time_s_ = sample.time_s;
        for (std::size_t c = 0; c < joints; ++c) {
            estimate.position_rad[c] = state_[c].z0;
            estimate.velocity_rad_s[c] = state_[c].z1;
            estimate.acceleration_rad_s2[c] = state_[c].z2;
        }
    }

private:
    double lipschitz_;  // rad/s^3
    std::vector<levant::State> state_;
    double previous_time_s_ = 0.0;
    bool started_ = false;
};

}  // namespace

ESTBENCH_PLUGIN(LevantDifferentiator)

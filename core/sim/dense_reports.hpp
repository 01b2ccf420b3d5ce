// Internal to core/sim: turns integrator step ends into truth rows at the exact report times
// k / rate. Inside a step, q and u are the cubic Hermite interpolant Simbody uses for its own
// dense output (IntegratorRep::interpolateOrder3); u-dot there is either realized by Simbody on a
// scratch State (no State is ever copied) or interpolated between realized step ends, see
// AccelerationReports in simulation.hpp.
#pragma once

#include "sim/plant.hpp"
#include "sim/truth_recorder.hpp"

#include <Simbody.h>

#include <cstddef>
#include <vector>

namespace estbench::sim_detail {

// What a step end contributes: y = (q, u), its time derivative, and the applied torque.
struct StepEnd {
    double t_s = 0.0;
    std::vector<double> q, qdot, u, udot, torque;
    double energy_j = 0.0;
};

class DenseReporter {
public:
    DenseReporter(TruthRecorder& recorder, double rate_hz, std::size_t report_count, AccelerationReports mode);

    // A continuous stretch of the simulation with one plant. `state` is its first state,
    // realized through Stage::Acceleration; reports due at or before its time are written.
    void begin_segment(Plant& plant, const SimTK::State& state);
    // Every step end, realized through Stage::Acceleration.
    void step_end(const SimTK::State& state);
    // Writes what is still pending up to the segment's last step end.
    void end_segment();

    bool done() const { return next_ >= count_; }
    double next_report_time_s() const { return report_time_s(next_); }

private:
    double report_time_s(std::size_t k) const { return double(k) / rate_hz_; }
    void capture(const SimTK::State& state, StepEnd& out) const;
    void write_exact(const StepEnd& end);
    void write_realized(const StepEnd& a, const StepEnd& b, double t_s);
    // The plant's scratch State at t_s with the row's q_ and u_, realized to `stage`.
    const SimTK::State& set_scratch(double t_s, SimTK::Stage stage);
    // Reports inside (steps_[i], steps_[i + 1]], interpolated from steps_[i - 1 .. i + 2].
    void write_interpolated(std::size_t i);

    TruthRecorder& recorder_;
    double rate_hz_;
    std::size_t count_;
    AccelerationReports mode_;
    std::size_t next_ = 0;  // next report index
    Plant* plant_ = nullptr;
    std::size_t n_ = 0;
    // Step ends of the current segment still needed; steps_[pending_] starts the first interval
    // whose reports are not yet written.
    std::vector<StepEnd> steps_;
    std::size_t size_ = 0;
    std::size_t pending_ = 0;
    std::vector<double> q_, u_, udot_, torque_;  // one interpolated row
};

}  // namespace estbench::sim_detail

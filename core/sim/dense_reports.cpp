#include "sim/dense_reports.hpp"

#include <algorithm>

namespace estbench::sim_detail {
namespace {

void copy(const SimTK::Vector& from, std::vector<double>& to) {
    to.resize(std::size_t(from.size()));
    for (int i = 0; i < from.size(); ++i) to[std::size_t(i)] = from[i];
}

// Simbody's interpolateOrder3 (IntegratorRep.h): cubic Hermite on [a.t, b.t], for q (from q
// and qdot) and u (from u and udot).
void hermite(const StepEnd& a, const StepEnd& b, double t_s, double* q, double* u) {
    const double h = b.t_s - a.t_s, d = (t_s - a.t_s) / h;
    const double cy1 = d * d * (3 - 2 * d), cy0 = 1 - cy1;
    const double hdd1 = h * d * (d - 1), cf1 = hdd1 * d, cf0 = cf1 - hdd1;
    for (std::size_t i = 0; i < a.q.size(); ++i) q[i] = cy0 * a.q[i] + cy1 * b.q[i] + cf0 * a.qdot[i] + cf1 * b.qdot[i];
    for (std::size_t i = 0; i < a.u.size(); ++i) u[i] = cy0 * a.u[i] + cy1 * b.u[i] + cf0 * a.udot[i] + cf1 * b.udot[i];
}

}  // namespace

DenseReporter::DenseReporter(TruthRecorder& recorder, double rate_hz, std::size_t report_count,
                             AccelerationReports mode)
    : recorder_(recorder), rate_hz_(rate_hz), count_(report_count), mode_(mode), steps_(8) {}

void DenseReporter::capture(const SimTK::State& state, StepEnd& out) const {
    out.t_s = state.getTime();
    copy(state.getQ(), out.q);
    copy(state.getQDot(), out.qdot);
    copy(state.getU(), out.u);
    copy(state.getUDot(), out.udot);
    if (plant_->controller)
        copy(plant_->controller->applied_torque(state), out.torque);
    else
        out.torque.clear();
    out.energy_j = recorder_.wants_energy() ? plant_->model->system().calcEnergy(state) : 0.0;
}

void DenseReporter::write_exact(const StepEnd& end) {
    recorder_.write(next_, {end.t_s, end.q.data(), end.u.data(), end.udot.data(),
                            end.torque.empty() ? nullptr : end.torque.data(), end.energy_j});
    ++next_;
}

void DenseReporter::write_realized(const StepEnd& a, const StepEnd& b, double t_s) {
    hermite(a, b, t_s, q_.data(), u_.data());
    double energy = 0.0;
    if (mode_ == AccelerationReports::realized_by_simbody) {
        const SimTK::State& s = set_scratch(t_s, SimTK::Stage::Acceleration);
        copy(s.getUDot(), udot_);
        if (plant_->controller) copy(plant_->controller->applied_torque(s), torque_);
        if (recorder_.wants_energy()) energy = plant_->model->system().calcEnergy(s);
    } else {
        computed_accelerations(*plant_, t_s, q_.data(), u_.data(), udot_.data(), torque_.data());
        // Energy needs the state realized; only tests ask for it.
        if (recorder_.wants_energy())
            energy = plant_->model->system().calcEnergy(set_scratch(t_s, SimTK::Stage::Dynamics));
    }
    recorder_.write(next_, {t_s, q_.data(), u_.data(), udot_.data(),
                            plant_->controller ? torque_.data() : nullptr, energy});
    ++next_;
}

const SimTK::State& DenseReporter::set_scratch(double t_s, SimTK::Stage stage) {
    SimTK::State& s = plant_->scratch;
    s.setTime(t_s);
    SimTK::Vector& q = s.updQ();
    for (int i = 0; i < q.size(); ++i) q[i] = q_[std::size_t(i)];
    SimTK::Vector& u = s.updU();
    for (int i = 0; i < u.size(); ++i) u[i] = u_[std::size_t(i)];
    plant_->model->system().realize(s, stage);
    return s;
}

void DenseReporter::write_interpolated(std::size_t i) {
    const StepEnd& a = steps_[i];
    const StepEnd& b = steps_[i + 1];
    // Lagrange nodes: up to four step ends around the interval, all inside this segment.
    const std::size_t first = i > 0 ? i - 1 : i;
    const std::size_t last = std::min(i + 2, size_ - 1);
    while (!done() && report_time_s(next_) <= b.t_s) {
        const double t_s = report_time_s(next_);
        if (t_s == b.t_s) {
            write_exact(b);
            continue;
        }
        hermite(a, b, t_s, q_.data(), u_.data());
        std::fill(udot_.begin(), udot_.end(), 0.0);
        std::fill(torque_.begin(), torque_.end(), 0.0);
        for (std::size_t m = first; m <= last; ++m) {
            double weight = 1.0;
            for (std::size_t l = first; l <= last; ++l)
                if (l != m) weight *= (t_s - steps_[l].t_s) / (steps_[m].t_s - steps_[l].t_s);
            for (std::size_t j = 0; j < n_; ++j) udot_[j] += weight * steps_[m].udot[j];
            if (plant_->controller)
                for (std::size_t j = 0; j < n_; ++j) torque_[j] += weight * steps_[m].torque[j];
        }
        // Energy needs the state realized; only tests ask for it.
        const double energy = recorder_.wants_energy()
                                  ? plant_->model->system().calcEnergy(set_scratch(t_s, SimTK::Stage::Dynamics))
                                  : 0.0;
        recorder_.write(next_, {t_s, q_.data(), u_.data(), udot_.data(),
                                plant_->controller ? torque_.data() : nullptr, energy});
        ++next_;
    }
}

void DenseReporter::begin_segment(Plant& plant, const SimTK::State& state) {
    plant_ = &plant;
    n_ = std::size_t(state.getNU());
    for (std::vector<double>* v : {&q_, &u_, &udot_, &torque_}) v->assign(n_, 0.0);
    size_ = 0;
    pending_ = 0;
    capture(state, steps_[size_++]);
    while (!done() && report_time_s(next_) <= state.getTime()) write_exact(steps_[0]);
}

void DenseReporter::step_end(const SimTK::State& state) {
    if (size_ == steps_.size()) {
        // Keep only what the pending intervals and their Lagrange nodes need.
        const std::size_t keep_from = pending_ > 0 ? pending_ - 1 : 0;
        std::rotate(steps_.begin(), steps_.begin() + std::ptrdiff_t(keep_from), steps_.end());
        size_ -= keep_from;
        pending_ -= keep_from;
    }
    capture(state, steps_[size_++]);
    if (mode_ != AccelerationReports::interpolated) {
        const StepEnd& a = steps_[size_ - 2];
        const StepEnd& b = steps_[size_ - 1];
        while (!done() && report_time_s(next_) <= b.t_s) {
            const double t_s = report_time_s(next_);
            if (t_s == b.t_s)
                write_exact(b);
            else
                write_realized(a, b, t_s);
        }
        pending_ = size_ - 1;
        return;
    }
    // Interpolated: an interval's reports wait until the step end after it is known.
    while (pending_ + 2 < size_) write_interpolated(pending_++);
}

void DenseReporter::end_segment() {
    if (mode_ == AccelerationReports::interpolated)
        while (pending_ + 1 < size_) write_interpolated(pending_++);
    plant_ = nullptr;
}

}  // namespace estbench::sim_detail

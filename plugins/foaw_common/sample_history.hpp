// Sample history for first-order adaptive windowing (FOAW): the last n_max + 1 samples of a
// series, readable newest-first as one contiguous array, and the time steps back from the
// newest sample shared by every joint. Header-only; used by the foaw_endfit and foaw_bestfit
// plugins (this folder has no CMakeLists.txt, so the plugin glob skips it).
#pragma once

#include <cstddef>
#include <vector>

namespace estbench::foaw {

// A ring buffer stored twice over (data[h] and data[h + capacity]), so that the newest
// `capacity` values are always contiguous newest-first from data[h]: windows need no modulo.
class MirroredRing {
public:
    explicit MirroredRing(std::size_t capacity) : capacity_(capacity), data_(2 * capacity, 0.0) {}

    void push(double value) {
        head_ = (head_ == 0 ? capacity_ : head_) - 1;
        data_[head_] = value;
        data_[head_ + capacity_] = value;
    }

    // newest_first()[j] is the value pushed j pushes ago, for j < capacity (and < pushes made).
    const double* newest_first() const { return data_.data() + head_; }

private:
    std::size_t capacity_;
    std::size_t head_ = 0;
    std::vector<double> data_;
};

// One series as a window finder sees it at the newest sample k:
//   value[j] = x_{k-j}, dt[j] = t_k - t_{k-j} (s, > 0 for j >= 1), inv_dt[j] = 1 / dt[j],
// for j = 0 .. intervals. `intervals` (>= 1) is the largest window allowed: the cap n_max or
// the history available, whichever is smaller.
struct SeriesWindow {
    const double* value;
    const double* dt;
    const double* inv_dt;
    std::size_t intervals;
};

// The time steps back from the newest sample, computed once per sample for all joints.
class TimeSteps {
public:
    explicit TimeSteps(std::size_t max_intervals)
        : dt_(max_intervals + 1, 0.0), inv_dt_(max_intervals + 1, 0.0) {}

    // times[j] = t_{k-j}; fills dt[j] = t_k - t_{k-j} and its reciprocal for j = 1..intervals.
    void update(const double* times_newest_first, std::size_t intervals) {
        const double t_newest = times_newest_first[0];
        for (std::size_t j = 1; j <= intervals; ++j) {
            dt_[j] = t_newest - times_newest_first[j];
            inv_dt_[j] = 1.0 / dt_[j];
        }
    }

    const double* dt() const { return dt_.data(); }
    const double* inv_dt() const { return inv_dt_.data(); }

private:
    std::vector<double> dt_;
    std::vector<double> inv_dt_;
};

}  // namespace estbench::foaw

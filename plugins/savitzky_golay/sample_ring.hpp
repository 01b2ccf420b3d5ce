// The samples of the fit window: a ring of (time, positions of every joint), oldest first,
// that grows by doubling and never shrinks (one allocation pattern per run, none at steady state).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace estbench::savitzky_golay {

class SampleRing {
public:
    explicit SampleRing(std::size_t joints) : joints_(joints) { reserve(64); }

    std::size_t size() const { return size_; }
    // Sample i counted from the oldest (0) to the newest (size() - 1).
    double time_s(std::size_t i) const { return time_s_[slot(i)]; }
    const double* position_rad(std::size_t i) const { return &position_rad_[slot(i) * joints_]; }

    void push_back(double time_s, std::span<const double> position_rad) {
        if (size_ == capacity_) reserve(2 * capacity_);
        const std::size_t s = slot(size_);
        time_s_[s] = time_s;
        for (std::size_t c = 0; c < joints_; ++c) position_rad_[s * joints_ + c] = position_rad[c];
        ++size_;
    }
    void pop_front() {
        head_ = (head_ + 1) & (capacity_ - 1);
        --size_;
    }

private:
    std::size_t slot(std::size_t i) const { return (head_ + i) & (capacity_ - 1); }
    void reserve(std::size_t capacity) {  // capacity: a power of two
        std::vector<double> time(capacity), position(capacity * joints_);
        for (std::size_t i = 0; i < size_; ++i) {
            time[i] = time_s(i);
            for (std::size_t c = 0; c < joints_; ++c) position[i * joints_ + c] = position_rad(i)[c];
        }
        time_s_.swap(time);
        position_rad_.swap(position);
        capacity_ = capacity;
        head_ = 0;
    }

    std::size_t joints_;
    std::vector<double> time_s_, position_rad_;
    std::size_t capacity_ = 0, head_ = 0, size_ = 0;
};

}  // namespace estbench::savitzky_golay

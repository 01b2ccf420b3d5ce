// The upper convex hull of points added in non-decreasing x, and its support query
// max_v (y_v + b x_v): the largest value of the line family y + b x over all points added.
// Used by the incremental best-fit FOAW (bestfit_window.hpp) to bound every residual of a
// window at once; the lower hull is the same chain on (x, -y).
//
// Adding a point is Andrew's monotone chain: pop the last vertex while it does not make a
// right turn, amortized O(1). The query walks from the previous answer (windows grow one
// sample at a time and their slopes change little) and falls back to a binary search on the
// unimodal sequence of vertex values, O(log n) at worst.
//
// Rounding: the turn tests and the query are computed in double, so the chain is the hull only
// to within rounding: the query's answer is within a few ulps of the window's values per vertex
// ever removed (bestfit_window.hpp sizes its margin to that, times the window length).
#pragma once

#include <cstddef>
#include <vector>

namespace estbench::foaw {

class SupportChain {
public:
    void clear() {
        size_ = 0;
        hint_ = 0;
    }

    void reserve(std::size_t points) {
        if (x_.size() < points) {
            x_.resize(points);
            y_.resize(points);
        }
    }

    // x must not decrease from one call to the next; reserve() room for every point first.
    void add(double x, double y) {
        while (size_ >= 1 && x_[size_ - 1] == x) {  // same x: the higher point dominates
            if (y_[size_ - 1] >= y) return;
            --size_;
        }
        while (size_ >= 2) {
            const double cross = (x_[size_ - 1] - x_[size_ - 2]) * (y - y_[size_ - 2]) -
                                 (y_[size_ - 1] - y_[size_ - 2]) * (x - x_[size_ - 2]);
            if (cross < 0.0) break;  // a right turn: the last vertex stays on the hull
            --size_;
        }
        x_[size_] = x;
        y_[size_] = y;
        ++size_;
    }

    std::size_t size() const { return size_; }

    // max over the chain's vertices of y + b x (as computed); the chain must not be empty.
    double max_value(double b) {
        std::size_t v = hint_ < size_ ? hint_ : size_ - 1;
        double gv = value(v, b);
        if (v + 1 < size_ && value(v + 1, b) > gv) {
            // The maximum lies to the right: a step or two, then bisection.
            ++v;
            gv = value(v, b);
            if (v + 1 < size_ && value(v + 1, b) > gv) v = first_peak(v + 1, size_ - 1, b);
        } else if (v > 0 && value(v - 1, b) > gv) {
            --v;
            gv = value(v, b);
            if (v > 0 && value(v - 1, b) > gv) v = first_peak(0, v - 1, b);
        }
        hint_ = v;
        return value(v, b);
    }

private:
    double value(std::size_t v, double b) const { return y_[v] + b * x_[v]; }

    // The first vertex in [lo, hi] whose successor is not higher (hi if none).
    std::size_t first_peak(std::size_t lo, std::size_t hi, double b) const {
        while (lo < hi) {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (value(mid + 1, b) > value(mid, b))
                lo = mid + 1;
            else
                hi = mid;
        }
        return lo;
    }

    std::vector<double> x_, y_;
    std::size_t size_ = 0;
    std::size_t hint_ = 0;
};

}  // namespace estbench::foaw

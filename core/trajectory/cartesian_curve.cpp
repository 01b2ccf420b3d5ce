#include "trajectory/cartesian_curve.hpp"

#include <cmath>

namespace estbench {

double CartesianCurve::length_m() const {
    constexpr int kSamples = 2000;  // ample for the curves above: relative error ~1e-7
    double length = 0.0;
    Point3 previous = position_m(0.0);
    for (int k = 1; k <= kSamples; ++k) {
        const Point3 p = position_m(static_cast<double>(k) / kSamples);
        length += std::hypot(p[0] - previous[0], p[1] - previous[1], p[2] - previous[2]);
        previous = p;
    }
    return length;
}

}  // namespace estbench

#include "trajectory/minimum_jerk.hpp"

#include <algorithm>

namespace estbench {

ScalarMotion minimum_jerk_unit(double tau) {
    const double x = std::clamp(tau, 0.0, 1.0);
    const double x2 = x * x;
    const double x3 = x2 * x;
    ScalarMotion m;
    m.position = x3 * (10.0 + x * (-15.0 + 6.0 * x));
    m.velocity = x2 * (30.0 + x * (-60.0 + 30.0 * x));
    m.acceleration = x * (60.0 + x * (-180.0 + 120.0 * x));
    return m;
}

ScalarMotion minimum_jerk_move(double distance, double duration_s, double t_s) {
    const ScalarMotion unit = minimum_jerk_unit(t_s / duration_s);
    ScalarMotion m;
    m.position = distance * unit.position;
    m.velocity = distance * unit.velocity / duration_s;
    m.acceleration = distance * unit.acceleration / (duration_s * duration_s);
    return m;
}

}  // namespace estbench

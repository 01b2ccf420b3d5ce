#include "trajectory/plane_basis.hpp"

#include "trajectory/trajectory_error.hpp"

#include <cmath>

namespace estbench {

namespace {

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Point3 normalized(const Point3& a) {
    const double n = std::sqrt(dot(a, a));
    return {a[0] / n, a[1] / n, a[2] / n};
}

}  // namespace

PlaneBasis plane_basis(Point3 normal) {
    const double norm = std::sqrt(dot(normal, normal));
    if (!(norm > 0.0) || !std::isfinite(norm)) throw TrajectoryError("curve: the plane normal must be a non-zero vector");
    const Point3 n = normalized(normal);
    Point3 axis{1.0, 0.0, 0.0};
    if (std::abs(n[0]) > 0.9) axis = {0.0, 1.0, 0.0};
    const double along = dot(axis, n);
    PlaneBasis basis;
    basis.e1 = normalized({axis[0] - along * n[0], axis[1] - along * n[1], axis[2] - along * n[2]});
    const Point3& e = basis.e1;
    basis.e2 = {n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]};
    return basis;
}

}  // namespace estbench

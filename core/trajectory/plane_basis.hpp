// An orthonormal basis (e1, e2) of the plane normal to a direction: how the circle and the
// figure-eight are laid in space. e1 is the base x axis projected into the plane (the y axis
// when x is nearly normal to it), e2 = n x e1, so a horizontal curve (n = +z) has e1 = x, e2 = y.
#pragma once

#include "trajectory/cartesian_curve.hpp"

namespace estbench {

struct PlaneBasis {
    Point3 e1{};
    Point3 e2{};
};

// Throws TrajectoryError on a zero or non-finite normal.
PlaneBasis plane_basis(Point3 normal);

}  // namespace estbench

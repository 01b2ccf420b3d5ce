// Curves for the end effector in Cartesian space, parametrized by u in [0, 1]: a circle, a
// figure-eight (lemniscate of Gerono) and a smooth curve through via points (centripetal
// Catmull-Rom). Only positions: the scenario reader solves inverse kinematics at knots along u
// and the joint path (joint_path_trajectory.hpp) carries the derivatives.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace estbench {

using Point3 = std::array<double, 3>;

class CartesianCurve {
public:
    virtual ~CartesianCurve() = default;
    // The point at u (clamped to [0, 1]), in metres in the robot's base frame.
    virtual Point3 position_m(double u) const = 0;
    // "circle", "figure_eight", "through"
    virtual std::string kind() const = 0;
    // Arc length (m), by dense sampling: sizes the knot spacing and is printed by --plan.
    double length_m() const;
};

// centre + radius (cos(a) e1 + sin(a) e2), a = start_angle + 2 pi turns u; e1, e2 span the
// plane normal to `normal` (e1 is the base x axis projected into the plane, or y if x is
// normal to it). turns < 0 goes clockwise about `normal`. Throws TrajectoryError on radius <= 0,
// turns == 0 or a zero normal.
std::shared_ptr<const CartesianCurve> make_circle(Point3 center_m, double radius_m, Point3 normal,
                                                  double start_angle_rad, double turns);

// centre + half_width sin(p) e1 + half_height sin(2 p) e2, p = 2 pi turns u: starts and ends
// at the centre, where the two lobes cross. Throws TrajectoryError on a non-positive size,
// turns == 0 or a zero normal.
std::shared_ptr<const CartesianCurve> make_figure_eight(Point3 center_m, double half_width_m,
                                                        double half_height_m, Point3 normal,
                                                        double turns);

// A smooth curve through `points` in order (at least 2; the first is where the hand is): a
// centripetal Catmull-Rom spline (alpha = 1/2, no cusps or self-intersections within a
// segment) with the end tangents mirrored, parametrized so that u is proportional to the
// spline's own parameter. Throws TrajectoryError on fewer than 2 points or repeated points.
std::shared_ptr<const CartesianCurve> make_via_point_curve(std::vector<Point3> points);

}  // namespace estbench

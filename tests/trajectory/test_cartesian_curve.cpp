// The Cartesian curves against their closed forms: a circle's points lie at its radius in its
// plane, a figure-eight crosses itself at its centre, a via-point curve passes its points.
#include "trajectory/cartesian_curve.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

constexpr double kPi = 3.141592653589793;

double distance(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

TEST(CartesianCurve, HorizontalCircleStartsOnXAndTurnsCounterClockwise) {
    const auto circle = make_circle({0.4, -0.3, 0.05}, 0.08, {0, 0, 1}, 0.0, 2.0);
    const Point3 start = circle->position_m(0.0);
    EXPECT_NEAR(start[0], 0.48, 1e-15);
    EXPECT_NEAR(start[1], -0.30, 1e-15);
    // A quarter of one turn (u = 1/8 of two turns) is at +y.
    const Point3 quarter = circle->position_m(0.125);
    EXPECT_NEAR(quarter[0], 0.40, 1e-15);
    EXPECT_NEAR(quarter[1], -0.22, 1e-15);
    for (double u = 0.0; u <= 1.0; u += 0.01) {
        const Point3 p = circle->position_m(u);
        EXPECT_NEAR(std::hypot(p[0] - 0.4, p[1] + 0.3), 0.08, 1e-15);
        EXPECT_DOUBLE_EQ(p[2], 0.05);
    }
    EXPECT_NEAR(circle->length_m(), 2.0 * 2.0 * kPi * 0.08, 1e-5);  // 2000 chords: 1.6e-6 short
}

TEST(CartesianCurve, TiltedCircleLiesInItsPlane) {
    const Point3 n{0.0, 1.0, 1.0};  // 45° tilt about x
    const auto circle = make_circle({0, 0, 0}, 0.1, n, 0.3, -1.0);
    for (double u = 0.0; u <= 1.0; u += 0.05) {
        const Point3 p = circle->position_m(u);
        EXPECT_NEAR(p[1] + p[2], 0.0, 1e-15);
        EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 0.1, 1e-15);
    }
}

TEST(CartesianCurve, FigureEightCrossesAtItsCentre) {
    const auto eight = make_figure_eight({0.5, 0.0, 0.1}, 0.1, 0.04, {0, 0, 1}, 1.0);
    EXPECT_LT(distance(eight->position_m(0.0), {0.5, 0.0, 0.1}), 1e-15);
    EXPECT_LT(distance(eight->position_m(0.5), {0.5, 0.0, 0.1}), 1e-15);
    EXPECT_LT(distance(eight->position_m(1.0), {0.5, 0.0, 0.1}), 1e-15);
    // x = a sin p, y = b sin 2p: at p = pi/4 (u = 1/8), x = a / sqrt 2 and y = b.
    const Point3 p = eight->position_m(0.125);
    EXPECT_NEAR(p[0], 0.5 + 0.1 / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(p[1], 0.04, 1e-15);
}

TEST(CartesianCurve, ViaPointCurvePassesItsPointsInOrder) {
    const std::vector<Point3> points{{0, 0, 0}, {0.1, 0.05, 0}, {0.2, 0, 0.02}, {0.3, 0.05, 0}};
    const auto curve = make_via_point_curve(points);
    EXPECT_LT(distance(curve->position_m(0.0), points.front()), 1e-15);
    EXPECT_LT(distance(curve->position_m(1.0), points.back()), 1e-15);
    // Each interior point is reached somewhere along u, in order.
    double after = 0.0;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        double best = INFINITY, best_u = 0.0;
        for (double u = after; u <= 1.0; u += 1e-5)
            if (const double d = distance(curve->position_m(u), points[i]); d < best) {
                best = d;
                best_u = u;
            }
        EXPECT_LT(best, 1e-5) << "point " << i;
        EXPECT_GT(best_u, after);
        after = best_u;
    }
}

TEST(CartesianCurve, RefusesDegenerateCurves) {
    EXPECT_THROW(make_circle({0, 0, 0}, 0.0, {0, 0, 1}, 0.0, 1.0), TrajectoryError);
    EXPECT_THROW(make_circle({0, 0, 0}, 0.1, {0, 0, 0}, 0.0, 1.0), TrajectoryError);
    EXPECT_THROW(make_circle({0, 0, 0}, 0.1, {0, 0, 1}, 0.0, 0.0), TrajectoryError);
    EXPECT_THROW(make_via_point_curve({{0, 0, 0}}), TrajectoryError);
    EXPECT_THROW(make_via_point_curve({{0, 0, 0}, {0, 0, 0}}), TrajectoryError);
}

}  // namespace
}  // namespace estbench

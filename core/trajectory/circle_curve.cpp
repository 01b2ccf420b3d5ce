// make_circle and make_figure_eight: the two closed parametric curves.
#include "trajectory/cartesian_curve.hpp"
#include "trajectory/plane_basis.hpp"
#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

namespace {

constexpr double kTwoPi = 6.283185307179586;

Point3 in_plane(const Point3& center, const PlaneBasis& b, double x, double y) {
    return {center[0] + x * b.e1[0] + y * b.e2[0], center[1] + x * b.e1[1] + y * b.e2[1],
            center[2] + x * b.e1[2] + y * b.e2[2]};
}

class Circle final : public CartesianCurve {
public:
    Circle(Point3 center, double radius, PlaneBasis basis, double start, double turns)
        : center_(center), radius_(radius), basis_(basis), start_(start), turns_(turns) {}
    Point3 position_m(double u) const override {
        const double a = start_ + kTwoPi * turns_ * std::clamp(u, 0.0, 1.0);
        return in_plane(center_, basis_, radius_ * std::cos(a), radius_ * std::sin(a));
    }
    std::string kind() const override { return "circle"; }

private:
    Point3 center_;
    double radius_;
    PlaneBasis basis_;
    double start_;
    double turns_;
};

class FigureEight final : public CartesianCurve {
public:
    FigureEight(Point3 center, double half_width, double half_height, PlaneBasis basis, double turns)
        : center_(center), half_width_(half_width), half_height_(half_height), basis_(basis), turns_(turns) {}
    Point3 position_m(double u) const override {
        const double p = kTwoPi * turns_ * std::clamp(u, 0.0, 1.0);
        return in_plane(center_, basis_, half_width_ * std::sin(p), half_height_ * std::sin(2.0 * p));
    }
    std::string kind() const override { return "figure_eight"; }

private:
    Point3 center_;
    double half_width_;
    double half_height_;
    PlaneBasis basis_;
    double turns_;
};

void check_turns(double turns) {
    if (!(std::abs(turns) > 0.0) || !std::isfinite(turns)) throw TrajectoryError("curve: turns must be non-zero");
}

}  // namespace

std::shared_ptr<const CartesianCurve> make_circle(Point3 center_m, double radius_m, Point3 normal,
                                                  double start_angle_rad, double turns) {
    if (!(radius_m > 0.0)) throw TrajectoryError("circle: radius must be > 0");
    check_turns(turns);
    return std::make_shared<Circle>(center_m, radius_m, plane_basis(normal), start_angle_rad, turns);
}

std::shared_ptr<const CartesianCurve> make_figure_eight(Point3 center_m, double half_width_m,
                                                        double half_height_m, Point3 normal,
                                                        double turns) {
    if (!(half_width_m > 0.0) || !(half_height_m > 0.0))
        throw TrajectoryError("figure-eight: half width and half height must be > 0");
    check_turns(turns);
    return std::make_shared<FigureEight>(center_m, half_width_m, half_height_m, plane_basis(normal), turns);
}

}  // namespace estbench

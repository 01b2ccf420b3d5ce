// make_via_point_curve: Boost.Math's centripetal Catmull-Rom spline through the via points.
// Boost needs four points and treats the ends as if the curve were closed, so a mirrored
// ghost point is added before the first and after the last (p0 - (p1 - p0), pn + (pn - pn-1))
// and only the part from p0 to pn is used.
#include "trajectory/cartesian_curve.hpp"
#include "trajectory/trajectory_error.hpp"

#include <boost/math/interpolators/catmull_rom.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace estbench {

namespace {

constexpr double kAlpha = 0.5;  // centripetal

double distance(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

class ViaPointCurve final : public CartesianCurve {
public:
    explicit ViaPointCurve(std::vector<Point3> points)
        : first_(points.front()), last_(points.back()), spline_(with_ghosts(points)) {
        const std::size_t n = points.size();
        begin_s_ = std::pow(distance(points[1], points[0]), kAlpha);
        end_s_ = spline_.max_parameter() - std::pow(distance(points[n - 1], points[n - 2]), kAlpha);
    }
    Point3 position_m(double u) const override {
        if (u <= 0.0) return first_;
        if (u >= 1.0) return last_;
        return spline_(begin_s_ + u * (end_s_ - begin_s_));
    }
    std::string kind() const override { return "through"; }

private:
    static std::vector<Point3> with_ghosts(const std::vector<Point3>& p) {
        const std::size_t n = p.size();
        std::vector<Point3> all;
        all.push_back({2 * p[0][0] - p[1][0], 2 * p[0][1] - p[1][1], 2 * p[0][2] - p[1][2]});
        all.insert(all.end(), p.begin(), p.end());
        all.push_back({2 * p[n - 1][0] - p[n - 2][0], 2 * p[n - 1][1] - p[n - 2][1], 2 * p[n - 1][2] - p[n - 2][2]});
        return all;
    }

    Point3 first_, last_;
    boost::math::catmull_rom<Point3> spline_;
    double begin_s_ = 0.0, end_s_ = 0.0;
};

}  // namespace

std::shared_ptr<const CartesianCurve> make_via_point_curve(std::vector<Point3> points) {
    if (points.size() < 2) throw TrajectoryError("via-point curve: needs at least 2 points");
    for (std::size_t i = 1; i < points.size(); ++i)
        if (distance(points[i], points[i - 1]) < 1e-6)
            throw TrajectoryError("via-point curve: points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                  " are the same (closer than 1 µm)");
    try {
        return std::make_shared<ViaPointCurve>(std::move(points));
    } catch (const std::domain_error& e) {  // e.g. the last point equals the first
        throw TrajectoryError(std::string("via-point curve: ") + e.what());
    }
}

}  // namespace estbench

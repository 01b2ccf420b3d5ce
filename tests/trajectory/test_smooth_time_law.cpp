// The path time law: rest at both ends, constant rate U = 1 / (T - ramp) between the ramps,
// and u', u'' the exact derivatives of u (checked against central differences).
#include "trajectory/smooth_time_law.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

TEST(SmoothTimeLaw, StartsAndEndsAtRestAndCoversTheWholePath) {
    const SmoothTimeLaw law(4.0, 1.0);
    const ScalarMotion start = law.evaluate(0.0), end = law.evaluate(4.0);
    EXPECT_DOUBLE_EQ(start.position, 0.0);
    EXPECT_DOUBLE_EQ(start.velocity, 0.0);
    EXPECT_DOUBLE_EQ(start.acceleration, 0.0);
    EXPECT_NEAR(end.position, 1.0, 1e-15);
    EXPECT_NEAR(end.velocity, 0.0, 1e-15);
    EXPECT_NEAR(end.acceleration, 0.0, 1e-15);
}

TEST(SmoothTimeLaw, CruisesAtOneOverDurationMinusRamp) {
    const SmoothTimeLaw law(4.0, 1.0);
    EXPECT_DOUBLE_EQ(law.cruise_rate_per_s(), 1.0 / 3.0);
    const ScalarMotion middle = law.evaluate(2.0);
    EXPECT_DOUBLE_EQ(middle.velocity, 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(middle.acceleration, 0.0);
    // A ramp covers U ramp / 2: at t = 1 s, u = 1/6; the middle is at u = 1/2.
    EXPECT_NEAR(law.evaluate(1.0).position, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(middle.position, 0.5, 1e-15);
}

TEST(SmoothTimeLaw, DerivativesMatchCentralDifferences) {
    const SmoothTimeLaw law(3.0, 1.2);
    const double h = 1e-5;
    for (double t : {0.1, 0.7, 1.19, 1.5, 2.2, 2.9}) {
        const ScalarMotion m = law.evaluate(t);
        EXPECT_NEAR(m.velocity, (law.evaluate(t + h).position - law.evaluate(t - h).position) / (2 * h), 1e-8) << t;
        EXPECT_NEAR(m.acceleration, (law.evaluate(t + h).velocity - law.evaluate(t - h).velocity) / (2 * h), 1e-6)
            << t;
    }
}

TEST(SmoothTimeLaw, RefusesARampLongerThanHalfTheDuration) {
    EXPECT_THROW(SmoothTimeLaw(2.0, 1.5), TrajectoryError);
    EXPECT_THROW(SmoothTimeLaw(2.0, 0.0), TrajectoryError);
    EXPECT_NO_THROW(SmoothTimeLaw(2.0, 1.0));
}

}  // namespace
}  // namespace estbench

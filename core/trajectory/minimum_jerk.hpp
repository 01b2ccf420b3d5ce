// The minimum-jerk (quintic) rest-to-rest profile, the building block of every smooth move:
//   s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,  tau = t / T in [0, 1],
// which starts and ends with zero velocity and zero acceleration (Flash & Hogan 1985).
// A move of `distance` over `duration_s` peaks in speed at its midpoint, at
//   15/8 * distance / duration_s,
// and in acceleration at tau = 1/2 -+ sqrt(3)/6, at 10 / sqrt(3) * distance / duration_s^2.
#pragma once

namespace estbench {

// Position, velocity and acceleration of one scalar coordinate.
struct ScalarMotion {
    double position = 0.0;
    double velocity = 0.0;
    double acceleration = 0.0;
};

inline constexpr double kMinimumJerkPeakSpeedFactor = 15.0 / 8.0;
inline constexpr double kMinimumJerkPeakAccelerationFactor = 5.773502691896258;  // 10 / sqrt(3)

// The normalized profile s(tau) and its first two derivatives with respect to tau; tau is
// clamped to [0, 1].
ScalarMotion minimum_jerk_unit(double tau);

// A rest-to-rest move by `distance` (any unit) over `duration_s` > 0, evaluated at t_s
// (clamped to [0, duration_s]); position is measured from the start.
ScalarMotion minimum_jerk_move(double distance, double duration_s, double t_s);

}  // namespace estbench

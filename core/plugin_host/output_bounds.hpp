// The physical bounds beyond which an estimate is invalid output, whatever the robot: no
// joint of a real arm turns more than 1e4 rad (1,600 turns) from its zero within a log, moves
// faster than 1e6 rad/s or accelerates more than 1e9 rad/s^2. A finite value beyond these
// (say 1e300) would only turn a run's error metrics into infinities, so it is rejected like NaN.
// Variances are bounded by the square of their quantity's bound.
#pragma once

namespace estbench {

inline constexpr double kMaxAbsPositionRad = 1e4;
inline constexpr double kMaxAbsVelocityRadS = 1e6;
inline constexpr double kMaxAbsAccelerationRadS2 = 1e9;

}  // namespace estbench

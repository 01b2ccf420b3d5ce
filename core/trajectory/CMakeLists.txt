# Reference trajectories the simulated arm is asked to follow: minimum-jerk joint segments,
# sinusoids, chirps, and joint paths along Cartesian curves (circle, figure-eight, via points). Pure maths, no Simbody; the headers stay C++17 because core/sim includes
# the interface.
add_library(estbench_trajectory STATIC
  minimum_jerk.cpp
  joint_segment_trajectory.cpp
  segment_timing.cpp
  phase_law.cpp
  oscillation_trajectory.cpp
  trajectory_scan.cpp
  move_limit_check.cpp
  cartesian_curve.cpp
  plane_basis.cpp
  circle_curve.cpp
  via_point_curve.cpp
  smooth_time_law.cpp
  joint_path_trajectory.cpp
  path_timing.cpp
  chained_trajectory.cpp)
target_include_directories(estbench_trajectory PUBLIC ${ESTBENCH_CORE_DIR})
target_compile_features(estbench_trajectory PUBLIC cxx_std_17)
target_compile_options(estbench_trajectory PRIVATE -Wall -Wextra -Wpedantic)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_trajectory)

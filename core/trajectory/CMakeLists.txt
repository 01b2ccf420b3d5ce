# Reference trajectories the simulated arm is asked to follow: minimum-jerk joint segments,
# sinusoids and chirps. Pure maths, no Simbody; the headers stay C++17 because core/sim includes
# the interface.
add_library(estbench_trajectory STATIC
  minimum_jerk.cpp
  joint_segment_trajectory.cpp
  segment_timing.cpp
  phase_law.cpp
  oscillation_trajectory.cpp
  trajectory_scan.cpp)
target_include_directories(estbench_trajectory PUBLIC ${ESTBENCH_CORE_DIR})
target_compile_features(estbench_trajectory PUBLIC cxx_std_17)
target_compile_options(estbench_trajectory PRIVATE -Wall -Wextra -Wpedantic)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_trajectory)

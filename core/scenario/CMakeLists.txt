# Scenario files (YAML) -> a resolved Scenario (robot, reference trajectory, payload events,
# integrator settings, default sensor), its content hash, and the pipeline to ground truth.
add_library(estbench_scenario STATIC
  scenario_node.cpp
  scenario_angles.cpp
  joint_targets.cpp
  waypoint_trajectory_reader.cpp
  motion_builder.cpp
  cartesian_path_reader.cpp
  limit_messages.cpp
  number_text.cpp
  realism_guards.cpp
  path_tracking_error.cpp
  oscillation_trajectory_reader.cpp
  scenario_loader.cpp
  scenario_hash.cpp
  simulate_scenario.cpp
  scenario_realism.cpp
  truth_rate.cpp)
target_include_directories(estbench_scenario PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_scenario
  PUBLIC estbench_trajectory estbench_series estbench_robot estbench_sim estbench_sensor estbench_yaml yaml-cpp
  PRIVATE estbench_hashing)
target_compile_features(estbench_scenario PUBLIC cxx_std_20)
target_compile_options(estbench_scenario PRIVATE -Wall -Wextra -Wpedantic)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_scenario)

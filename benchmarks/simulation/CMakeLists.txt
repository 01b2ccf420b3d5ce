# simulation_benchmarks: simulated seconds per wall second of a 10 s pick-and-place motion with
# a payload, truth reported at 1 kHz and at 10 kHz.
add_executable(simulation_benchmarks simulation_benchmarks.cpp)
target_link_libraries(simulation_benchmarks PRIVATE estbench_sim estbench_trajectory benchmark::benchmark)
target_compile_definitions(simulation_benchmarks PRIVATE ESTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(simulation_benchmarks PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/benchmarks)

# scoring_benchmarks: the time to score one run (15 s, 6 joints, truth at 10 kHz) at each
# sampling rate, on report times and with jitter, and the time to measure it with the sensor.
add_executable(scoring_benchmarks scoring_benchmarks.cpp)
target_link_libraries(scoring_benchmarks PRIVATE estbench_scoring estbench_sensor benchmark::benchmark)
set_target_properties(scoring_benchmarks PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/benchmarks)

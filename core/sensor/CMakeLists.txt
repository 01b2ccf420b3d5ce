# The position sensor model: sampling, noise, quantization, dropped samples, timestamp jitter.
add_library(estbench_sensor STATIC
  sensor_model.cpp
  sensor_yaml.cpp
  measure.cpp
  stamp_model.cpp
  burst_process.cpp
  sample_instants.cpp
  portable_random.cpp)
target_include_directories(estbench_sensor PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_sensor
  PUBLIC estbench_series estbench_truth_interpolation estbench_yaml yaml-cpp)
# No fused multiply-add contraction: the same seed gives the same bits on every platform.
target_compile_options(estbench_sensor PRIVATE -Wall -Wextra
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_sensor)

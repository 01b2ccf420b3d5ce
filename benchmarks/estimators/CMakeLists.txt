# estimator_benchmarks: ns per joint-sample of every estimator plugin's update, through the host.
add_executable(estimator_benchmarks estimator_benchmarks.cpp)
target_link_libraries(estimator_benchmarks PRIVATE estbench_plugin_host benchmark::benchmark)
target_compile_definitions(estimator_benchmarks PRIVATE
  ESTBENCH_PLUGIN_DIR="${ESTBENCH_PLUGIN_OUTPUT_DIR}")
add_dependencies(estimator_benchmarks finite_difference kalman kalman_cv kalman_cj kalman_adaptive
  foaw_endfit foaw_bestfit alpha_beta_gamma butterworth_difference levant_differentiator
  savitzky_golay)
set_target_properties(estimator_benchmarks PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/benchmarks)

# log_estimator_benchmarks: ns per joint-sample of the whole-log (ABI 1.1) plugins' one call.
add_executable(log_estimator_benchmarks log_estimator_benchmarks.cpp)
target_link_libraries(log_estimator_benchmarks PRIVATE estbench_plugin_host benchmark::benchmark)
target_compile_definitions(log_estimator_benchmarks PRIVATE
  ESTBENCH_PLUGIN_DIR="${ESTBENCH_PLUGIN_OUTPUT_DIR}")
add_dependencies(log_estimator_benchmarks savitzky_golay_centred kalman_rts)
set_target_properties(log_estimator_benchmarks PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/benchmarks)

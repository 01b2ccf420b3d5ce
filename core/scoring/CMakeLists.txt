# Scoring an estimator's output against the truth (precision, delay, jitter, consistency) and
# summarizing its CPU cost. Definitions: docs/metrics.md.
add_library(estbench_scoring STATIC
  score_estimates.cpp
  scoring_truth.cpp
  shifted_error.cpp
  delay_search.cpp
  rest_periods.cpp
  cpu_cost.cpp
  vector_isa.cpp)
target_include_directories(estbench_scoring PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_scoring PUBLIC estbench_series estbench_truth_interpolation)
# No fused multiply-add contraction: identical inputs give identical metrics on every platform.
target_compile_options(estbench_scoring PRIVATE -Wall -Wextra
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_scoring)
# The delay sweeps' 32-byte vectors cross no function boundary (always_inline), so GCC's note
# that AVX passes them differently from the baseline does not apply.
set_source_files_properties(shifted_error.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>")

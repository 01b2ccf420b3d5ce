# Plain data types shared by every module (header-only).
add_library(estbench_series INTERFACE)
target_include_directories(estbench_series INTERFACE ${ESTBENCH_CORE_DIR})
target_compile_features(estbench_series INTERFACE cxx_std_17)

# Quintic Hermite interpolation of a truth series between report times (sensor and scoring).
add_library(estbench_truth_interpolation STATIC truth_interpolation.cpp)
target_link_libraries(estbench_truth_interpolation PUBLIC estbench_series)
# No fused multiply-add contraction: the same inputs give the same bits on every platform.
target_compile_options(estbench_truth_interpolation PRIVATE -Wall -Wextra
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

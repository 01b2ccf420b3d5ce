# Runs one estimator instance over a position log: the estimates, per-update CPU time, and
# failures (a plugin error, a non-finite output) as data.
add_library(estbench_estimation STATIC run_estimator.cpp)
target_include_directories(estbench_estimation PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_estimation PUBLIC estbench_plugin_host estbench_series)
target_compile_features(estbench_estimation PUBLIC cxx_std_20)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_estimation)

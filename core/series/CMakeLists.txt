# Plain data types shared by every module (header-only).
add_library(estbench_series INTERFACE)
target_include_directories(estbench_series INTERFACE ${ESTBENCH_CORE_DIR})
target_compile_features(estbench_series INTERFACE cxx_std_17)

# The reporting layer: every file estbench writes (estimates CSV, and later leaderboards and
# figures' data). Each writer is one *.cpp here; writes are atomic (temp file + rename).
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(estbench_report STATIC ${report_sources})
target_include_directories(estbench_report PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_report PUBLIC estbench_series PRIVATE estbench_results)
target_compile_features(estbench_report PUBLIC cxx_std_20)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_report)

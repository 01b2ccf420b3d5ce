# Tests: one folder per module (tests/<module>/CMakeLists.txt), one file per unit.
include(GoogleTest)

# estbench_add_test(<name> SOURCES <file>... [LIBRARIES <target>...])
# One GoogleTest executable; its tests are registered with ctest one by one.
function(estbench_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ESTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ESTBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ESTBENCH_PLUGIN_DIR="${ESTBENCH_PLUGIN_OUTPUT_DIR}"
    ESTBENCH_TEST_PLUGIN_DIR="${ESTBENCH_TEST_PLUGIN_DIR}"
    ESTBENCH_HOSTILE_PLUGIN_DIR="${ESTBENCH_HOSTILE_PLUGIN_DIR}"
    ESTBENCH_CLI="$<TARGET_FILE:estbench>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Misbehaving and example plugins used by the tests, each a real shared library.
set(ESTBENCH_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
# Raw-C libraries that misbehave at load, unload or in a call: one folder each, <dir>/<name>/.
set(ESTBENCH_HOSTILE_PLUGIN_DIR ${CMAKE_BINARY_DIR}/hostile_plugins)

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

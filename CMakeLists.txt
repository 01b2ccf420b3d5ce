cmake_minimum_required(VERSION 3.25)
project(estbench VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Benchmark harness for joint velocity and acceleration estimators")

# C++20 everywhere except the files that include Simbody (see core/sim/CMakeLists.txt):
# Simbody 3.7's headers do not compile as C++20 with GCC 12.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Plugins and the host export only what they mean to export.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ESTBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ESTBENCH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(EstbenchPlugin)

find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED)
find_package(Simbody 3.7 CONFIG REQUIRED)
find_path(FCCP_INCLUDE_DIR csv.h PATH_SUFFIXES libfccp REQUIRED)

# Every built plugin lands in one folder, which the host searches by default.
set(ESTBENCH_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
set(ESTBENCH_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/estbench/plugins)

add_subdirectory(core)
add_subdirectory(plugins)

if(ESTBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(ESTBENCH_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(benchmarks)
endif()

# SDK package: `find_package(estbench)` gives estbench::sdk and estbench_add_plugin().
include(CMakePackageConfigHelpers)
# It also tells a plugin project where the installed plugins and the estbench binary are.
set(ESTBENCH_INSTALL_EXECUTABLE ${CMAKE_INSTALL_BINDIR}/estbench)
configure_package_config_file(cmake/estbenchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/estbenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/estbench
  PATH_VARS ESTBENCH_INSTALL_PLUGIN_DIR ESTBENCH_INSTALL_EXECUTABLE)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/estbenchConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(EXPORT estbenchTargets NAMESPACE estbench:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/estbench)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/estbenchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/estbenchConfigVersion.cmake
              cmake/EstbenchPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/estbench)

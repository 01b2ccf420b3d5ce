# libFuzzer targets for estbench's file readers, built with clang (Debian's clang-14 and
# libfuzzer-14-dev) and AddressSanitizer + UndefinedBehaviorSanitizer. A project of its own:
# scripts/fuzz.sh configures it into build/fuzz with clang; the main build registers short
# smoke runs of each target in ctest when clang is present (fuzz/smoke_tests.cmake).
#
# Each target compiles the reader's own sources (not the gcc-built libraries), so that all of
# estbench's code in it is instrumented; system libraries (yaml-cpp, urdfdom, tinyxml,
# OpenSSL) are used as installed.
cmake_minimum_required(VERSION 3.20)
project(estbench_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

get_filename_component(source_dir ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(core ${source_dir}/core)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)
find_package(Simbody 3.7 CONFIG REQUIRED)
find_library(tinyxml_library tinyxml REQUIRED)
find_path(fccp_include_dir csv.h PATH_SUFFIXES libfccp REQUIRED)

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
add_compile_options(${sanitizers} -fsanitize=fuzzer-no-link)
add_link_options(-fsanitize=address,undefined)

# The readers, as libraries of instrumented sources.
file(GLOB input_sources ${core}/input/*.cpp)
list(FILTER input_sources EXCLUDE REGEX "rosbag_messages\\.cpp$")  # ROS 1 libraries: see below
list(APPEND input_sources ${CMAKE_CURRENT_SOURCE_DIR}/bag_access_absent.cpp)
file(GLOB sensor_sources ${core}/sensor/*.cpp)
file(GLOB trajectory_sources ${core}/trajectory/*.cpp)
file(GLOB robot_sources ${core}/robot/*.cpp)
file(GLOB scenario_sources ${core}/scenario/*.cpp)
list(FILTER scenario_sources EXCLUDE REGEX "simulate_scenario\\.cpp$")  # Simbody: not a reader
# Cartesian scenario targets go through forward and inverse kinematics on the Simbody model:
# these files, C++17 and -UNDEBUG like core/sim (see core/sim/CMakeLists.txt).
set(kinematics_sources ${core}/sim/kinematics.cpp ${core}/sim/arm_model.cpp ${core}/sim/arm_forces.cpp
  ${core}/sim/chain_dynamics.cpp)
set(matrix_sources ${core}/matrix/yaml_fields.cpp ${core}/matrix/matrix_file.cpp)

add_library(fuzz_hashing STATIC ${core}/hashing/sha256.cpp)
target_link_libraries(fuzz_hashing PUBLIC OpenSSL::Crypto)
add_library(fuzz_input STATIC ${input_sources})
target_include_directories(fuzz_input SYSTEM PRIVATE ${fccp_include_dir})
target_link_libraries(fuzz_input PUBLIC Threads::Threads)
add_library(fuzz_sensor STATIC ${sensor_sources} ${core}/series/truth_interpolation.cpp
  ${core}/yaml/strict_node.cpp)  # the strict YAML module the sensor, matrix and scenario readers share
target_link_libraries(fuzz_sensor PUBLIC yaml-cpp)
add_library(fuzz_robot STATIC ${robot_sources})
target_link_libraries(fuzz_robot PUBLIC urdfdom::urdfdom_model yaml-cpp Eigen3::Eigen ${tinyxml_library})
add_library(fuzz_matrix STATIC ${matrix_sources})
target_link_libraries(fuzz_matrix PUBLIC fuzz_sensor fuzz_hashing yaml-cpp)
add_library(fuzz_kinematics STATIC ${kinematics_sources})
set_target_properties(fuzz_kinematics PROPERTIES CXX_STANDARD 17)
target_compile_options(fuzz_kinematics PRIVATE -UNDEBUG)
target_link_libraries(fuzz_kinematics PUBLIC fuzz_robot PRIVATE SimTKsimbody SimTKmath SimTKcommon)
add_library(fuzz_scenario STATIC ${scenario_sources} ${trajectory_sources})
target_link_libraries(fuzz_scenario PUBLIC fuzz_kinematics fuzz_robot fuzz_sensor fuzz_hashing yaml-cpp Eigen3::Eigen)
foreach(library fuzz_hashing fuzz_kinematics fuzz_input fuzz_sensor fuzz_robot fuzz_matrix fuzz_scenario)
  target_include_directories(${library} PUBLIC ${core})
endforeach()

function(fuzz_target name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE ESTBENCH_SOURCE_DIR="${source_dir}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
fuzz_target(fuzz_plain_csv fuzz_input)
fuzz_target(fuzz_rostopic_csv fuzz_input)
foreach(target fuzz_plain_csv fuzz_rostopic_csv)  # see reused_line_buffer.cpp
  target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reused_line_buffer.cpp)
endforeach()
fuzz_target(fuzz_matrix_yaml fuzz_matrix)
fuzz_target(fuzz_sensor_yaml fuzz_sensor)
fuzz_target(fuzz_scenario_yaml fuzz_scenario)
fuzz_target(fuzz_urdf fuzz_robot)

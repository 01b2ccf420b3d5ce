# An estimator plugin built outside the estbench tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<estbench install prefix> && cmake --build build
# then drop build/lowpass_difference.so into a plugin folder (see docs/writing-a-plugin.md).
cmake_minimum_required(VERSION 3.25)
project(lowpass_difference LANGUAGES CXX)
find_package(estbench 0.1 REQUIRED)
estbench_add_plugin(lowpass_difference SOURCES lowpass_difference.cpp)
install(TARGETS lowpass_difference LIBRARY DESTINATION ${ESTBENCH_PLUGIN_INSTALL_DIR})

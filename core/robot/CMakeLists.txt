# Reads a robot from a URDF (urdfdom) and a YAML side file into plain data (no Simbody).
find_library(ESTBENCH_TINYXML_LIBRARY tinyxml REQUIRED)  # urdfdom's own XML parser; gives line numbers
add_library(estbench_robot STATIC
  robot_description.cpp
  urdf_reader.cpp
  actuator_file.cpp)
target_include_directories(estbench_robot PUBLIC ${ESTBENCH_CORE_DIR})
target_compile_features(estbench_robot PUBLIC cxx_std_17)
target_compile_options(estbench_robot PRIVATE -Wall -Wextra)
target_link_libraries(estbench_robot
  PUBLIC estbench_series
  PRIVATE urdfdom::urdfdom_model yaml-cpp Eigen3::Eigen ${ESTBENCH_TINYXML_LIBRARY})
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_robot)

# Reads joint-position logs (plain CSV, `rostopic echo -p` CSV, ROS 1 bags) into PositionLog,
# CSV with the Fast C++ CSV Parser; every error names the file, line and column (or message).
add_library(estbench_input STATIC
  log_read_error.cpp
  csv_rows.cpp
  csv_fields.cpp
  log_format.cpp
  plain_log_reader.cpp
  rostopic_log_reader.cpp
  rosbag_log_reader.cpp
  read_position_log.cpp
  log_timing.cpp)
target_include_directories(estbench_input PUBLIC ${ESTBENCH_CORE_DIR})
target_include_directories(estbench_input SYSTEM PRIVATE ${FCCP_INCLUDE_DIR})
target_link_libraries(estbench_input PUBLIC estbench_series
                      PRIVATE estbench_rosbag_messages Threads::Threads)
target_compile_features(estbench_input PUBLIC cxx_std_20)
# fccp's csv.h trips -Wstringop-truncation (header noise, see debian-deps.md); only its user.
set_source_files_properties(csv_rows.cpp PROPERTIES COMPILE_OPTIONS "-Wno-stringop-truncation")
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_input)

# ROS 1 bags through Debian's rosbag_storage (librosbag-storage-dev) and sensor_msgs
# (libsensor-msgs-dev). Their catkin CMake files pull in ROS 2's ament through pluginlib, which
# needs a Python ament_package that a plain build does not have, so headers and libraries are
# found directly. Debian installs the ROS 2 headers that bag.h includes (pluginlib, class_loader,
# rcpputils, rcutils) one folder down: /usr/include/<package>/<package>/.
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h)
find_path(SENSOR_MSGS_INCLUDE_DIR sensor_msgs/JointState.h)
set(rosbag_include_dirs ${ROSBAG_INCLUDE_DIR} ${SENSOR_MSGS_INCLUDE_DIR})
foreach(package_header pluginlib/class_loader.hpp class_loader/class_loader.hpp
                       rcpputils/shared_library.hpp rcutils/types.h
                       ament_index_cpp/get_package_prefix.hpp)
  get_filename_component(package ${package_header} DIRECTORY)
  find_path(ROS_${package}_INCLUDE_DIR ${package_header} PATH_SUFFIXES ${package})
  list(APPEND rosbag_include_dirs ${ROS_${package}_INCLUDE_DIR})
endforeach()
set(rosbag_libraries)
foreach(library rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(ROS_${library}_LIBRARY ${library})
  list(APPEND rosbag_libraries ${ROS_${library}_LIBRARY})
endforeach()
if(NOT ROSBAG_INCLUDE_DIR OR NOT SENSOR_MSGS_INCLUDE_DIR OR "${rosbag_include_dirs};${rosbag_libraries}" MATCHES "NOTFOUND")
  message(FATAL_ERROR "ROS 1 bag support needs Debian's librosbag-storage-dev and "
          "libsensor-msgs-dev (scripts/install_deps.sh installs them); not found: "
          "${rosbag_include_dirs} ${rosbag_libraries}")
endif()
list(REMOVE_DUPLICATES rosbag_include_dirs)
# The ROS 1 headers and libraries, for this folder and for the tests that write bags.
add_library(estbench_ros1 INTERFACE)
target_include_directories(estbench_ros1 SYSTEM INTERFACE ${rosbag_include_dirs})
target_link_libraries(estbench_ros1 INTERFACE ${rosbag_libraries})
# The generated ROS message headers need C++17 (see rosbag_messages.hpp); this library's
# header uses standard types only, so the rest of the core stays C++20.
add_library(estbench_rosbag_messages STATIC rosbag_messages.cpp)
set_target_properties(estbench_rosbag_messages PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(estbench_rosbag_messages PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_rosbag_messages PRIVATE estbench_ros1)

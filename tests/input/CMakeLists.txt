# The log readers (plain and rostopic CSV, ROS 1 bags) on good files with exact values, and on
# malformed files, each error naming the file, line and column (or the bag message).
foreach(unit plain_log_reader rostopic_log_reader read_position_log csv_fields csv_rows log_timing)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_input)
endforeach()

# ROS 1 bags, written by the tests with the rosbag C++ API (C++17: see rosbag_messages.hpp).
add_library(estbench_rosbag_test_writer STATIC rosbag_test_writer.cpp)
set_target_properties(estbench_rosbag_test_writer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(estbench_rosbag_test_writer PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(estbench_rosbag_test_writer PRIVATE estbench_ros1)
estbench_add_test(test_rosbag_log_reader SOURCES test_rosbag_log_reader.cpp
                  LIBRARIES estbench_input estbench_rosbag_test_writer)

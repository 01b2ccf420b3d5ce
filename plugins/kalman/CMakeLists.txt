estbench_add_plugin(kalman SOURCES kalman.cpp)
target_include_directories(kalman PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kalman PRIVATE Eigen3::Eigen)
install(TARGETS kalman LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

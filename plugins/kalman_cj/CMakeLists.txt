estbench_add_plugin(kalman_cj SOURCES kalman_cj.cpp)
target_include_directories(kalman_cj PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kalman_cj PRIVATE Eigen3::Eigen)
install(TARGETS kalman_cj LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

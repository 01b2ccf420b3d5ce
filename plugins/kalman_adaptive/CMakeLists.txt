estbench_add_plugin(kalman_adaptive SOURCES kalman_adaptive.cpp)
target_include_directories(kalman_adaptive PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kalman_adaptive PRIVATE Eigen3::Eigen)
install(TARGETS kalman_adaptive LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

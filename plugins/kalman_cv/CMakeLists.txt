estbench_add_plugin(kalman_cv SOURCES kalman_cv.cpp)
target_include_directories(kalman_cv PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kalman_cv PRIVATE Eigen3::Eigen)
install(TARGETS kalman_cv LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

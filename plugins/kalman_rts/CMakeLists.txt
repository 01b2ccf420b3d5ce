estbench_add_plugin(kalman_rts SOURCES kalman_rts.cpp)
target_include_directories(kalman_rts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kalman_rts PRIVATE Eigen3::Eigen)
install(TARGETS kalman_rts LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

estbench_add_plugin(kalman SOURCES kalman.cpp)
target_link_libraries(kalman PRIVATE Eigen3::Eigen)
install(TARGETS kalman LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

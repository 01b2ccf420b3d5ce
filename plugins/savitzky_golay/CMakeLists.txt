estbench_add_plugin(savitzky_golay SOURCES savitzky_golay.cpp)
target_include_directories(savitzky_golay PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(savitzky_golay PRIVATE Eigen3::Eigen)
install(TARGETS savitzky_golay LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

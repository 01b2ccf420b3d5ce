estbench_add_plugin(lowpass_difference SOURCES lowpass_difference.cpp)
target_include_directories(lowpass_difference PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
install(TARGETS lowpass_difference LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

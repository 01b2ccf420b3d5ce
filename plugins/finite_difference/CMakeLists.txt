estbench_add_plugin(finite_difference SOURCES finite_difference.cpp)
install(TARGETS finite_difference LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

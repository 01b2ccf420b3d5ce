estbench_add_plugin(alpha_beta_gamma SOURCES alpha_beta_gamma.cpp)
target_include_directories(alpha_beta_gamma PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(alpha_beta_gamma PRIVATE Eigen3::Eigen)
install(TARGETS alpha_beta_gamma LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

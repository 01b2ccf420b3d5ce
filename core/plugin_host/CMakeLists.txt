# Finds, validates and loads estimator plugins with Boost.DLL; runs estimator instances.
add_library(estbench_plugin_host STATIC
  plugin_library.cpp
  plugin_catalog.cpp
  estimator_instance.cpp
  parameter_values.cpp)
target_include_directories(estbench_plugin_host PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_plugin_host
  PUBLIC estbench_sdk
  PRIVATE Boost::headers Boost::filesystem ${CMAKE_DL_LIBS})
# Relative to the install prefix (absolute if the user made CMAKE_INSTALL_LIBDIR absolute).
target_compile_definitions(estbench_plugin_host PRIVATE
  ESTBENCH_INSTALL_PLUGIN_DIR="${ESTBENCH_INSTALL_PLUGIN_DIR}")
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_plugin_host)

# Each *.cpp here is one test plugin, built as a real shared library into
# ${ESTBENCH_TEST_PLUGIN_DIR}/<name>.so. The file's first comment says how it misbehaves.
file(GLOB test_plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_target(estbench_test_plugins)
foreach(source IN LISTS test_plugin_sources)
  get_filename_component(name ${source} NAME_WE)
  estbench_add_plugin(test_plugin_${name} SOURCES ${source} OUTPUT_DIRECTORY ${ESTBENCH_TEST_PLUGIN_DIR})
  set_target_properties(test_plugin_${name} PROPERTIES OUTPUT_NAME ${name})
  add_dependencies(estbench_test_plugins test_plugin_${name})
endforeach()
# A file with the right name that is not a shared library at all.
# Longer than an ELF header (64 bytes), so the loader reads it and finds no ELF magic.
file(WRITE ${ESTBENCH_TEST_PLUGIN_DIR}/not_a_library.so
     "This is a text file named like a plugin. It is not an ELF shared library, so dlopen\n"
     "must refuse it and the host must list it as refused with the loader's reason.\n")
add_subdirectory(hostile)

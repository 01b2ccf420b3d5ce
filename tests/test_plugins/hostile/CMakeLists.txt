# Hostile raw-C test plugins: each *.c / *.cpp here is built against the C ABI alone (no SDK
# wrapper) into ${ESTBENCH_HOSTILE_PLUGIN_DIR}/<name>/<name>.so, one folder per library, so
# that a test adds exactly one bad library to the good ones with --plugin-dir. The first
# comment of each file says how it misbehaves.
file(GLOB hostile_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS hostile_sources)
  get_filename_component(name ${source} NAME_WE)
  estbench_add_plugin(hostile_plugin_${name} SOURCES ${source}
                      OUTPUT_DIRECTORY ${ESTBENCH_HOSTILE_PLUGIN_DIR}/${name})
  set_target_properties(hostile_plugin_${name} PROPERTIES OUTPUT_NAME ${name}
                        C_VISIBILITY_PRESET hidden)
  target_include_directories(hostile_plugin_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(estbench_test_plugins hostile_plugin_${name})
endforeach()

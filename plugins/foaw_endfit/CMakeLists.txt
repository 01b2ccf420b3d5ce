estbench_add_plugin(foaw_endfit SOURCES foaw_endfit.cpp)
# Shared FOAW code lives in plugins/foaw_common/ (header-only). No contraction into fused
# multiply-adds: the incremental window test's equality with the plain one relies on it.
target_include_directories(foaw_endfit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(foaw_endfit PRIVATE -ffp-contract=off)
install(TARGETS foaw_endfit LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})

# SHA-256 of files and texts (OpenSSL's libcrypto): run ids, matrix and plugin file hashes.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(estbench_hashing STATIC sha256.cpp)
target_include_directories(estbench_hashing PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_hashing PRIVATE OpenSSL::Crypto)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_hashing)

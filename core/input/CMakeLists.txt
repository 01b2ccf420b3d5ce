# Reads joint-position logs (plain CSV, `rostopic echo -p` CSV) into PositionLog, with the
# Fast C++ CSV Parser; every error names the file, line and column.
add_library(estbench_input STATIC
  log_read_error.cpp
  csv_rows.cpp
  csv_fields.cpp
  log_format.cpp
  plain_log_reader.cpp
  rostopic_log_reader.cpp
  read_position_log.cpp
  log_timing.cpp)
target_include_directories(estbench_input PUBLIC ${ESTBENCH_CORE_DIR})
target_include_directories(estbench_input SYSTEM PRIVATE ${FCCP_INCLUDE_DIR})
target_link_libraries(estbench_input PUBLIC estbench_series PRIVATE Threads::Threads)
target_compile_features(estbench_input PUBLIC cxx_std_20)
# fccp's csv.h trips -Wstringop-truncation (header noise, see debian-deps.md); only its user.
set_source_files_properties(csv_rows.cpp PROPERTIES COMPILE_OPTIONS "-Wno-stringop-truncation")
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_input)

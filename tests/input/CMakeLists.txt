# The log readers (plain and rostopic CSV) on good files with exact values, and on malformed
# files, each error naming the file, line and column.
foreach(unit plain_log_reader rostopic_log_reader read_position_log csv_fields log_timing)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_input)
endforeach()

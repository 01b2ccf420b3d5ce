# The reporting layer's writers: exact, deterministic numbers; atomic files.
foreach(unit estimates_csv atomic_file number_text)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_report)
endforeach()

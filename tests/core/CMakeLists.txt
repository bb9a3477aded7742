seastrip_test(test_core SOURCES test_result_grid.cpp test_parallel.cpp LINK seastrip_core)
# The allocator policy is process-wide: a program of its own.
seastrip_test(test_process_memory SOURCES test_process_memory.cpp LINK seastrip_core)

seastrip_test(test_core SOURCES test_result_grid.cpp test_parallel.cpp LINK seastrip_core)

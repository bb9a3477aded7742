seastrip_benchmark(bench_barge SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_barge.cpp LINK seastrip_barge)

seastrip_benchmark(bench_drift SOURCES bench_drift.cpp LINK seastrip_drift)

# Frank close-fit section solver: cost per section-frequency.
seastrip_benchmark(bench_closefit SOURCES bench_closefit.cpp LINK seastrip_section)

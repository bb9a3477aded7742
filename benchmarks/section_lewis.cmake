# Lewis-form (Ursell-Tasai) section solver: cost per section-frequency.
seastrip_benchmark(bench_lewis SOURCES bench_lewis.cpp LINK seastrip_section)

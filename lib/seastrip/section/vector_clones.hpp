#pragma once
// SEASTRIP_VECTOR_CLONES: compile a hot loop also for AVX-512F and AVX2 and pick
// the widest the processor has, as the program starts (GCC's target_clones, an
// ifunc resolved once), while the build itself stays at the x86-64 baseline
// (SSE2) and runs anywhere. The section library is compiled with
// -ffp-contract=off (section/CMakeLists.txt): AVX-512F has fused multiply-adds,
// which GCC would otherwise contract a * b + c to, so every clone rounds every
// operation as the baseline does, and results are the same bit for bit on every
// machine; only the vector width differs.
// Elsewhere (other compilers and architectures, sanitizer builds) the macro is
// empty.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__SANITIZE_ADDRESS__)
#define SEASTRIP_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SEASTRIP_VECTOR_CLONES
#endif

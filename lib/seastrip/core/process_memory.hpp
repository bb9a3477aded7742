#pragma once
// The allocator policy of a seastrip process.

namespace seastrip {

// Keeps freed heap memory in the process for reuse. The strip engine solves
// sections on every core, each solve allocating and freeing its matrices
// (0.1-1 MB); glibc returns the top of a thread's arena to the kernel after
// such frees (madvise) and maps larger blocks afresh, so every solve faulted
// its memory in again: on the S-175 with Lewis sections 1.1 million page
// faults and 9.7 s of system time (docs/performance.md). With glibc's trim
// and mmap thresholds raised (256 MB, 32 MB) the memory is reused.
//
// And keeps the first faults few: what a run keeps (the close-fit panellings of
// every strip and level, the solutions; 53 MB on the S-175 at zero speed) is
// touched once, 4 kB page by page, and on a virtual machine a page fault costs
// microseconds (11 000 faults, 13% of that run's CPU time, docs/performance.md).
// So the heap is grown by 192 MB of address space at the start and marked for
// transparent huge pages (madvise; a 2 MB page per fault where the kernel's THP
// setting allows it, "madvise" or "always"). Nothing is touched in advance: the
// resident memory stays what the run uses, in 2 MB steps. The worker threads
// keep arenas of their own (glibc's default): with one arena for all, the
// threads met at its lock, and on two cores the Wigley I Lewis run
// (bench_seakeeping BM_FullRun/lewis) took 351 ms against 165 ms, the S-175
// Lewis run 1.28 s of wall time against 0.69 s (docs/performance.md). glibc's
// tunable glibc.malloc.hugetlb=1 gives every arena huge pages but can only be
// set in the environment before the process starts; so the arenas the worker
// threads will use are made here, one per further hardware thread, each grown
// by 30 MB of address space and marked for huge pages the same way (glibc
// passes an exiting thread's arena on to the next thread). On the S-175 at
// zero speed: 5 600 page faults to 1 600, CPU time 0.314 to 0.279 s on one
// core (docs/performance.md).
//
// A front end calls it once at the start of main (the CLI; the benchmarks, so
// that they measure what a run pays). The library never calls it: a process
// policy is its host's to choose, so the Python module leaves the interpreter's
// allocator as it is. Does nothing where the C library has no such setting.
void keep_freed_memory() noexcept;

}  // namespace seastrip

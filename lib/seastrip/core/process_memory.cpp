#include "seastrip/core/process_memory.hpp"

// <cstdlib> first: __GLIBC__ comes from <features.h>, which only a C library
// header brings in; without one the test below is false and this function
// was compiled empty (as it had been since it moved here).
#include <cstdlib>

#if defined(__GLIBC__)
#include <cstddef>
#include <cstdint>
#include <latch>
#include <malloc.h>
#include <sys/mman.h>
#include <thread>
#include <unistd.h>
#include <vector>
#endif

namespace seastrip {

#if defined(__GLIBC__) && defined(M_TRIM_THRESHOLD) && defined(M_MMAP_THRESHOLD) && defined(M_TOP_PAD) && \
    defined(MADV_HUGEPAGE)
namespace {

constexpr int trim_threshold = 256 << 20;
constexpr int heap_reserve = 192 << 20;  // below the trim threshold, so free() keeps it
constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;

// Grows the heap by heap_reserve at once (address space only: no page is
// touched) and asks the kernel for transparent huge pages on it.
void reserve_huge_page_heap() noexcept {
  mallopt(M_TOP_PAD, heap_reserve);
  void* probe = std::malloc(1 << 20);  // more than the fresh heap's top: makes malloc extend the heap
  if (!probe) return;
  const auto first = (reinterpret_cast<std::uintptr_t>(probe) + huge_page - 1) & ~(huge_page - 1);
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Only where the block came from the heap (below its top, not a separate mapping).
  if (top > first && top - first <= std::uintptr_t{heap_reserve} + (2u << 20))
    madvise(reinterpret_cast<void*>(first), top - first, MADV_HUGEPAGE);
  std::free(probe);
  mallopt(M_TOP_PAD, 128 << 10);  // glibc's default again for any later growth
}

// The same for the worker threads' arenas. glibc gives each thread its own
// arena, a heap of its own mapped as 64 MB of address space (HEAP_MAX_SIZE on
// 64-bit systems) aligned to its size, and made writable only as far as the
// arena has grown, page by page, with no top pad. Threads that exit leave
// their arena for the next thread (its free list), so parallel_for's threads,
// made anew for every call, keep coming back to the same few. Each of
// hardware_concurrency() - 1 threads, alive at once so that each has an arena
// of its own, grows its arena once by a block of arena_reserve (writable
// address space, nothing touched), frees it (the trim threshold keeps it) and
// marks the heap for transparent huge pages. A guess at the layout that turns
// out wrong costs nothing but the pages: madvise only changes how the kernel
// backs memory, never what a program reads.
constexpr std::size_t arena_reserve = 30u << 20;          // below M_MMAP_THRESHOLD (32 MB): from the arena
constexpr std::uintptr_t arena_heap = std::uintptr_t{64} << 20;  // HEAP_MAX_SIZE

void reserve_huge_page_arenas() noexcept {
  const unsigned threads = std::thread::hardware_concurrency();
  if (threads < 2) return;
  const auto probes_wanted = static_cast<std::ptrdiff_t>(threads - 1);
  std::latch probed(probes_wanted);
  auto probe = [&probed] {
    void* block = std::malloc(arena_reserve);
    const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const auto at = reinterpret_cast<std::uintptr_t>(block);
    // A thread's arena, not the main heap below the program break (the main
    // arena serves a thread when glibc can make no arena of its own).
    if (block && at > top) madvise(reinterpret_cast<void*>(at & ~(arena_heap - 1)), arena_heap, MADV_HUGEPAGE);
    std::free(block);
    probed.arrive_and_wait();  // every probe holds its arena until all have one
  };
  std::vector<std::jthread> probes;
  try {
    probes.reserve(static_cast<std::size_t>(probes_wanted));
    for (std::ptrdiff_t t = 0; t < probes_wanted; ++t) probes.emplace_back(probe);
  } catch (...) {
    // No more threads to be had: the ones made must not wait for the rest.
    probed.count_down(probes_wanted - static_cast<std::ptrdiff_t>(probes.size()));
  }
}  // the probes joined: their arenas wait on glibc's free list for parallel_for's threads

}  // namespace
#endif

void keep_freed_memory() noexcept {
#if defined(__GLIBC__) && defined(M_TRIM_THRESHOLD) && defined(M_MMAP_THRESHOLD)
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#if defined(M_TOP_PAD) && defined(MADV_HUGEPAGE)
  static_assert(heap_reserve < trim_threshold);
  reserve_huge_page_heap();
  reserve_huge_page_arenas();
#endif
#endif
}

}  // namespace seastrip

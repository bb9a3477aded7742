#include "seastrip/core/process_memory.hpp"

// <cstdlib> first: __GLIBC__ comes from <features.h>, which only a C library
// header brings in; without one the test below is false and this function
// was compiled empty (as it had been since it moved here).
#include <cstdlib>

#if defined(__GLIBC__)
#include <cstdint>
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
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

}  // namespace
#endif

void keep_freed_memory() noexcept {
#if defined(__GLIBC__) && defined(M_TRIM_THRESHOLD) && defined(M_MMAP_THRESHOLD)
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#if defined(M_TOP_PAD) && defined(MADV_HUGEPAGE)
  static_assert(heap_reserve < trim_threshold);
  reserve_huge_page_heap();
#endif
#endif
}

}  // namespace seastrip

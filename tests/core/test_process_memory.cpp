// The CLI's allocator policy (core/process_memory.hpp): after
// keep_freed_memory(), the memory a worker thread allocates lies in a mapping
// marked for transparent huge pages, as the main heap's does, and the threads
// still allocate and free as usual. Its own test program: the policy is
// process-wide.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "seastrip/core/parallel.hpp"
#include "seastrip/core/process_memory.hpp"

namespace seastrip {
namespace {

// The VmFlags of the mapping holding `address`, from /proc/self/smaps ("" if
// there is no such file or mapping).
std::string mapping_flags(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> from >> dash >> to && dash == '-' && line.find(':') > line.find(' ')) {
      inside = from <= at && at < to;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

bool huge_pages_possible() {
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(setting, line) && line.find("[never]") == std::string::npos;
}

TEST(ProcessMemory, WorkerThreadsAllocateFromHugePageArenas) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one hardware thread: no worker arena";
  const int on_the_stack = 0;
  if (!huge_pages_possible() || mapping_flags(&on_the_stack).empty())
    GTEST_SKIP() << "no transparent huge pages or no /proc/self/smaps here";
  keep_freed_memory();
  // A thread made after the policy, as parallel_for makes its threads: a small
  // block comes from its arena, in a mapping advised for huge pages ("hg").
  std::string flags;
  std::thread([&flags] {
    void* block = std::malloc(4096);
    flags = mapping_flags(block);
    std::free(block);
  }).join();
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  // And the threads still allocate, write and free as usual.
  std::vector<std::vector<double>> results(64);
  parallel_for(results.size(), [&](std::size_t t) { results[t].assign(1u << (10 + t % 10), static_cast<double>(t)); });
  for (std::size_t t = 0; t < results.size(); ++t) {
    ASSERT_EQ(results[t].size(), std::size_t{1} << (10 + t % 10));
    EXPECT_EQ(results[t].back(), static_cast<double>(t));
  }
}

}  // namespace
}  // namespace seastrip

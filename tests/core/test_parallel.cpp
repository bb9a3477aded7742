// core/parallel.hpp: every task runs once, and an error comes back as a
// sequential loop would meet it.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "seastrip/core/parallel.hpp"

namespace {

using seastrip::parallel_for;

TEST(ParallelFor, RunsEveryTaskOnce) {
  for (std::size_t count : {0u, 1u, 2u, 3u, 1000u}) {
    std::vector<std::atomic<int>> runs(count);
    parallel_for(count, [&](std::size_t t) { ++runs[t]; });
    for (std::size_t t = 0; t < count; ++t) EXPECT_EQ(runs[t].load(), 1) << "task " << t << " of " << count;
  }
}

// Tasks 300 and 700 throw; the one a loop from 0 meets first is 300. Task 300
// throws only after 5 ms, so on two or more threads another one reaches 700 and
// throws first in time: the error rethrown must still be 300's. Tasks are handed
// out in order, so every task below 300 ran.
TEST(ParallelFor, RethrowsTheLowestFailedTask) {
  for (int repeat = 0; repeat < 20; ++repeat) {
    std::vector<std::atomic<int>> runs(1000);
    try {
      parallel_for(runs.size(), [&](std::size_t t) {
        ++runs[t];
        if (t == 300) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (t == 300 || t == 700) throw std::runtime_error("task " + std::to_string(t));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 300");
    }
    for (std::size_t t = 0; t <= 300; ++t) ASSERT_EQ(runs[t].load(), 1) << "task " << t;
  }
}

TEST(ParallelFor, AFailureStopsTheHandOut) {
  std::atomic<std::size_t> ran{0};
  EXPECT_THROW(parallel_for(100000, [&](std::size_t t) {
                 ++ran;
                 if (t == 0) throw std::runtime_error("first");
                 std::this_thread::sleep_for(std::chrono::microseconds(20));
               }),
               std::runtime_error);
  // Only the tasks the other threads took before they saw the stop (each a 20 us
  // sleep, against the microseconds the throw takes), not the 100000.
  EXPECT_LT(ran.load(), 1000u);
}

}  // namespace

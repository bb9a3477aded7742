#pragma once
// Independent tasks spread over the cores: the strip engine's section solves
// (every strip-frequency pair its own 2D problem) and the wave excitation of a
// speed (every frequency-heading pair), each on all cores with the threads made
// once per call, not per frequency.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

namespace seastrip {

// Calls task(t) for t = 0 .. count - 1 on min(count, hardware threads) threads
// (the caller's among them), handing the tasks out in increasing t. Each task
// must write only its own results (the order in which tasks finish is not
// fixed, so a result must not depend on it). A task that throws stops the
// hand-out; the tasks already handed out finish, and the exception of the
// lowest-numbered task that threw is rethrown: the one a sequential loop would
// have met first, since every task below it was handed out before it.
// std::thread::hardware_concurrency() counts the machine's online CPUs and does
// not follow the affinity mask (docs/performance.md, How to measure).
template <class Task>
void parallel_for(std::size_t count, Task&& task) {
  if (count == 0) return;
  const unsigned workers = static_cast<unsigned>(
      std::max<std::size_t>(1, std::min<std::size_t>(std::thread::hardware_concurrency(), count)));
  std::atomic<std::size_t> next{0};
  struct Failure {
    std::size_t task = std::numeric_limits<std::size_t>::max();  // none
    std::exception_ptr error;
  };
  std::vector<Failure> failures(workers);  // each worker's first (and last) failed task
  auto work = [&](unsigned id) {
    for (std::size_t t; (t = next.fetch_add(1)) < count;) {
      try {
        task(t);
      } catch (...) {
        failures[id] = {t, std::current_exception()};
        next.store(count);  // stop the others early
        return;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
  }
  const auto first = std::min_element(failures.begin(), failures.end(),
                                      [](const Failure& a, const Failure& b) { return a.task < b.task; });
  if (first->error) std::rethrow_exception(first->error);
}

}  // namespace seastrip

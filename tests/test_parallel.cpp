// Work over independent items on threads: every item once, the caller polled, the first
// error rethrown.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/measure/parallel.hpp"

using namespace vp;

TEST_CASE("parallel_for: every item exactly once, on any number of threads", "[parallel]") {
  for (int threads : {0, 1, 2, 7}) {
    std::vector<std::atomic<int>> seen(50);
    parallel_for(50, threads, [&](int k) { ++seen[k]; });
    int once = 0;
    for (const auto& s : seen) once += s.load() == 1;
    INFO("threads " << threads);
    CHECK(once == 50);
  }
  int calls = 0;
  parallel_for(0, 2, [&](int) { ++calls; });
  CHECK(calls == 0);
}

TEST_CASE("parallel_for: an item's exception reaches the caller and stops the rest", "[parallel]") {
  std::atomic<int> started{0};
  CHECK_THROWS_WITH(parallel_for(1000, 2,
                                 [&](int k) {
                                   ++started;
                                   if (k == 3) throw std::runtime_error("item 3 failed");
                                   std::this_thread::sleep_for(std::chrono::milliseconds(1));
                                 }),
                    "item 3 failed");
  CHECK(started.load() < 100);  // no more work handed out after the failure (items take 1 ms)
}

TEST_CASE("parallel_for: the caller's poll runs while the work does", "[parallel]") {
  std::atomic<bool> release{false};
  int polls = 0;
  parallel_for(
      2, 2,
      [&](int) {
        while (!release.load()) std::this_thread::yield();
      },
      [&] {
        if (++polls >= 2) release = true;
      });
  CHECK(polls >= 2);
}

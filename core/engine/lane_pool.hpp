// The threads that run one trajectory's domains (region by region, core/engine/engine_domains.cpp):
// started once and parked between windows, so each window costs a wake-up instead of a thread's
// start. Every lane runs on a pool thread and the caller waits: the threads stay where the
// scheduler put them. (Started afresh each window from a thread that is itself new each slice of
// a run, two lanes often landed on one core and took turns: 1.1 of 2 cores busy, 42,000 context
// switches in a second's run against 400, and slower than one thread; docs/PERFORMANCE.md.)
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vp {

class LanePool {
 public:
  explicit LanePool(int lanes);
  ~LanePool();
  LanePool(const LanePool&) = delete;
  LanePool& operator=(const LanePool&) = delete;
  int lanes() const { return static_cast<int>(threads_.size()); }
  // lane(k) for every k in [0, lanes()), each on its own thread; returns once all have
  // returned. lane must not throw.
  void run(const std::function<void(int)>& lane);

 private:
  void serve(int k);
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* lane_ = nullptr;
  std::uint64_t round_ = 0;  // the current run's number: a thread serves each once
  int running_ = 0;
  bool stop_ = false;
};

}  // namespace vp

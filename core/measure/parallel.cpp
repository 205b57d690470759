#include "core/measure/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace vp {

void parallel_for(int count, int threads, const std::function<void(int)>& fn, const std::function<void()>& poll) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(count, 1));
  std::atomic<int> next{0};
  int finished = 0;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable all_done;
  auto worker = [&] {
    for (int k; (k = next.fetch_add(1)) < count;) {
      try {
        fn(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out work
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (++finished == threads) all_done.notify_all();
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  // Poll about ten times a second, but return as soon as the work is done (runs go in short
  // slices: a fixed sleep here would idle the cores between them).
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (finished < threads) {
      if (poll) {
        lock.unlock();
        poll();
        lock.lock();
      }
      all_done.wait_for(lock, std::chrono::milliseconds(100), [&] { return finished == threads; });
    }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace vp

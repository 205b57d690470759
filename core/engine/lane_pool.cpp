#include "core/engine/lane_pool.hpp"

namespace vp {

LanePool::LanePool(int lanes) {
  for (int k = 0; k < lanes; ++k) threads_.emplace_back([this, k] { serve(k); });
}

LanePool::~LanePool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void LanePool::run(const std::function<void(int)>& lane) {
  std::unique_lock<std::mutex> lock(mutex_);
  lane_ = &lane;
  running_ = lanes();
  ++round_;
  start_.notify_all();
  done_.wait(lock, [this] { return running_ == 0; });
  lane_ = nullptr;
}

void LanePool::serve(int k) {
  std::uint64_t served = 0;
  for (;;) {
    const std::function<void(int)>* lane;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || round_ != served; });
      if (stop_) return;
      served = round_;
      lane = lane_;
    }
    (*lane)(k);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (--running_ == 0) done_.notify_one();
  }
}

}  // namespace vp

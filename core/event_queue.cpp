#include "core/event_queue.hpp"

#include <limits>

namespace vp {

void EventQueue::reset(int slots) {
  key_.assign(slots, std::numeric_limits<double>::infinity());
  heap_.resize(slots);
  where_.resize(slots);
  for (int s = 0; s < slots; ++s) heap_[s] = where_[s] = s;
}

void EventQueue::update(int slot, double time) {
  const double old = key_[slot];
  key_[slot] = time;
  if (time < old) sift_up(where_[slot]);
  else sift_down(where_[slot]);
}

void EventQueue::sift_up(int pos) {
  const int slot = heap_[pos];
  while (pos > 0) {
    const int parent = (pos - 1) / 2;
    if (!less(slot, heap_[parent])) break;
    heap_[pos] = heap_[parent];
    where_[heap_[pos]] = pos;
    pos = parent;
  }
  heap_[pos] = slot;
  where_[slot] = pos;
}

void EventQueue::sift_down(int pos) {
  const int n = size();
  const int slot = heap_[pos];
  for (;;) {
    int child = 2 * pos + 1;
    if (child >= n) break;
    if (child + 1 < n && less(heap_[child + 1], heap_[child])) ++child;
    if (!less(heap_[child], slot)) break;
    heap_[pos] = heap_[child];
    where_[heap_[pos]] = pos;
    pos = child;
  }
  heap_[pos] = slot;
  where_[slot] = pos;
}

bool EventQueue::check() const {
  for (int p = 1; p < size(); ++p)
    if (less(heap_[p], heap_[(p - 1) / 2])) return false;
  for (int s = 0; s < size(); ++s)
    if (heap_[where_[s]] != s) return false;
  return true;
}

}  // namespace vp

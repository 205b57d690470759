#include "core/event_queue.hpp"

#include <limits>

namespace vp {

void EventQueue::reset(int slots) {
  heap_.resize(slots);
  where_.resize(slots);
  for (int s = 0; s < slots; ++s) {
    heap_[s] = {key_from_time(std::numeric_limits<double>::infinity()), s};
    where_[s] = s;
  }
}

void EventQueue::update(int slot, double time) {
  const int pos = where_[slot];
  const Entry e{key_from_time(time), slot};
  if (less(e, heap_[pos])) sift_up(pos, e);
  else sift_down(pos, e);
}

void EventQueue::sift_up(int pos, Entry e) {
  while (pos > 0) {
    const int parent = (pos - 1) / kArity;
    if (!less(e, heap_[parent])) break;
    heap_[pos] = heap_[parent];
    where_[heap_[pos].slot] = pos;
    pos = parent;
  }
  heap_[pos] = e;
  where_[e.slot] = pos;
}

// The index of the least of four adjacent entries, with selections instead of branches: which
// child is least is a coin toss, so branches on it are mispredicted about half the time.
inline int EventQueue::least_of_four(const Entry* h, int first) {
  const int a = first + less(h[first + 1], h[first]);
  const int b = first + 2 + less(h[first + 3], h[first + 2]);
  // a + (b - a) * take_b, not `take_b ? b : a`: the compiler turns that into a branch.
  const int take_b = less(h[b], h[a]);
  return a + (b - a) * take_b;
}

void EventQueue::sift_down(int pos, Entry e) {
  const int n = size();
  Entry* h = heap_.data();
  for (;;) {
    const int first = kArity * pos + 1;
    if (first >= n) break;
    int child;
    if (first + kArity <= n) {
      child = least_of_four(h, first);
    } else {
      child = first;
      for (int c = first + 1; c < n; ++c)
        if (less(h[c], h[child])) child = c;
    }
    if (!less(h[child], e)) break;
    h[pos] = h[child];
    where_[h[pos].slot] = pos;
    pos = child;
  }
  h[pos] = e;
  where_[e.slot] = pos;
}

bool EventQueue::check() const {
  for (int p = 1; p < size(); ++p)
    if (less(heap_[p], heap_[(p - 1) / kArity])) return false;
  for (int s = 0; s < size(); ++s)
    if (heap_[where_[s]].slot != s) return false;
  return true;
}

}  // namespace vp

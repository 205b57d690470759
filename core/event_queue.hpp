// Indexed 4-ary min-heap with one slot per body: each body holds exactly its earliest
// predicted event, so an update is O(log N) and the queue never fills with stale entries.
// Keys live in the heap array beside their slot and a node's four children are adjacent, so
// the common update (the top event's body predicted again, pushed down) touches half the
// levels of a binary heap, one cache line each.
// Ties in time break on the slot index, which keeps the event order deterministic.
#pragma once

#include <cstdint>
#include <vector>

namespace vp {

class EventQueue {
 public:
  void reset(int slots);
  void update(int slot, double time);  // set the slot's key and restore heap order
  int top() const { return heap_[0].slot; }
  double top_time() const { return heap_[0].time; }
  double time_of(int slot) const { return heap_[where_[slot]].time; }
  int size() const { return static_cast<int>(heap_.size()); }
  bool check() const;
  // check(), with every index bounds-checked first (state read from a file).
  bool consistent(int slots) const {
    if (heap_.size() != static_cast<std::size_t>(slots) || where_.size() != static_cast<std::size_t>(slots)) return false;
    for (int s = 0; s < slots; ++s)
      if (where_[s] < 0 || where_[s] >= slots || heap_[where_[s]].slot != s) return false;
    return check();
  }
  template <class Archive>
  void serialize(Archive& a) {
    a.io(heap_);
    a.io(where_);
  }
  std::size_t memory_bytes() const { return heap_.capacity() * sizeof(Entry) + where_.capacity() * sizeof(int); }  // heap property and index consistency, for tests

  struct Entry {
    double time;
    int slot;
  };
  // Earlier time first, ties to the lower slot; evaluated without branches (see sift_down).
  static bool less(const Entry& a, const Entry& b) {
    return (a.time < b.time) | ((a.time == b.time) & (a.slot < b.slot));
  }

 private:
  static constexpr int kArity = 4;
  void sift_up(int pos, Entry e);
  void sift_down(int pos, Entry e);
  std::vector<Entry> heap_;
  std::vector<int> where_;  // slot -> heap position
};

}  // namespace vp

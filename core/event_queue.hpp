// Indexed binary min-heap with one slot per body: each body holds exactly its earliest
// predicted event, so an update is O(log N) and the queue never fills with stale entries.
// Ties in time break on the slot index, which keeps the event order deterministic.
#pragma once

#include <cstdint>
#include <vector>

namespace vp {

class EventQueue {
 public:
  void reset(int slots);
  void update(int slot, double time);  // set the slot's key and restore heap order
  int top() const { return heap_[0]; }
  double top_time() const { return key_[heap_[0]]; }
  double time_of(int slot) const { return key_[slot]; }
  int size() const { return static_cast<int>(heap_.size()); }
  bool check() const;  // heap property, for tests

 private:
  bool less(int a, int b) const { return key_[a] < key_[b] || (key_[a] == key_[b] && a < b); }
  void sift_up(int pos);
  void sift_down(int pos);
  std::vector<double> key_;
  std::vector<int> heap_;   // heap position -> slot
  std::vector<int> where_;  // slot -> heap position
};

}  // namespace vp

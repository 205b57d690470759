// Indexed 4-ary min-heap with one slot per body: each body holds exactly its earliest
// predicted event, so an update is O(log N) and the queue never fills with stale entries.
// Keys live in the heap array beside their slot and a node's four children are adjacent, so
// the common update (the top event's body predicted again, pushed down) touches half the
// levels of a binary heap, one cache line each.
// Ties in time break on the slot index, which keeps the event order deterministic.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace vp {

class EventQueue {
 public:
  void reset(int slots);
  void update(int slot, double time);  // set the slot's key and restore heap order
  int top() const { return heap_[0].slot; }
  double top_time() const { return time_from_key(heap_[0].key); }
  double time_of(int slot) const { return time_from_key(heap_[where_[slot]].key); }
  int size() const { return static_cast<int>(heap_.size()); }
  bool check() const;  // heap property and index consistency, for tests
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
  std::size_t memory_bytes() const { return heap_.capacity() * sizeof(Entry) + where_.capacity() * sizeof(int); }

 private:
  // The time as an unsigned integer with the same order (sign bit flipped for positives, all
  // bits for negatives; -0 and +0 both map next to each other, NaN never occurs): the heap's
  // comparisons become integer compares, cheaper than floating-point ones with their
  // unordered cases, and easy to combine without branches.
  static std::uint64_t key_from_time(double time) {
    std::uint64_t bits;
    std::memcpy(&bits, &time, sizeof bits);
    return bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
  }
  static double time_from_key(std::uint64_t key) {
    const std::uint64_t bits = key >> 63 ? key & ~(std::uint64_t{1} << 63) : ~key;
    double time;
    std::memcpy(&time, &bits, sizeof time);
    return time;
  }
  struct Entry {
    std::uint64_t key;  // key_from_time(time)
    std::int32_t slot;
  };
  // Earlier time first, ties to the lower slot; evaluated without branches (see sift_down).
  static bool less(const Entry& a, const Entry& b) {
    return (a.key < b.key) | ((a.key == b.key) & (a.slot < b.slot));
  }
  static constexpr int kArity = 4;
  static int least_of_four(const Entry* h, int first);
  void sift_up(int pos, Entry e);
  void sift_down(int pos, Entry e);
  std::vector<Entry> heap_;
  std::vector<int> where_;  // slot -> heap position
};

}  // namespace vp

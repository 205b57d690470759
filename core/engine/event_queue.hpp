// The event calendar: one slot per body holding its earliest predicted event, the earliest of
// all at hand, and an update in O(1) amortised time whatever the number of bodies.
//
// A calendar queue (Brown 1988; the structure EDMD codes use since Paul 2007): time is cut into
// buckets of one width. Events of the current bucket and earlier sit in a small indexed 4-ary
// heap, the `near` heap; later events in a ring of bucket lists (doubly linked through the
// slots, so moving a slot costs O(1)); events beyond the ring's span in an overflow list;
// events that never happen in a list of their own. When the near heap empties, the next
// bucket is poured into it. rebuild() chooses the width from the events at hand so a bucket
// holds about four: the heap stays a few entries deep instead of log4(N) levels.
//
// The order is earlier time first, ties to the lower slot, whatever the width and the layout,
// so the structure never changes a trajectory (and a checkpoint needs only the times).
//
// Named slots (a domain's calendar, core/engine/domain_calendar.hpp): a calendar of some of
// the bodies only, each of its slots standing for the body named by name(slot); ties then go
// to the lower name, so that the order is the one calendar of all bodies would give.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace vp {

// (A cache line of its own: region by region, each domain's thread writes its own calendar.)
class alignas(64) EventQueue {
 public:
  void reset(int slots);  // every slot at `never` (infinite time), each its own name
  // Named slots: `slots` slots at never, each named kNoName; grow() adds slots the same way.
  // The ring's buckets are sized for `ring_slots` events (the bodies a domain expects), not
  // for its slots: a domain keeps room for more bodies than it usually holds.
  static constexpr std::int32_t kNoName = 0x7fffffff;
  void reset_named(int slots, int ring_slots);
  void grow(int slots);
  // The name of a slot at never (its time infinite: it is in no order yet).
  void set_name(int slot, std::int32_t name) { place_[static_cast<std::size_t>(slot)].name = name; }
  std::int32_t name(int slot) const { return place_[static_cast<std::size_t>(slot)].name; }
  // Named slots: slot k named names[k] at times[k] (k < names.size(), the rest kNoName at
  // never), then rebuilt.
  void load_named(const std::vector<std::int32_t>& names, const std::vector<double>& times);
  void update(int slot, double time);  // set the slot's time
  // Chooses the bucket width again from the times at hand (after a full prediction pass).
  void rebuild();
  // The first old_of_new.size() slots renamed, slot k taking the time of slot old_of_new[k]
  // (the engine's memory order); later slots keep theirs. Rebuilt (the order holds ties to the
  // lower slot, so the renamed slots' ties may pop in another order).
  void renumber(const std::vector<int>& old_of_new) {
    std::vector<double> time(time_);
    for (std::size_t k = 0; k < old_of_new.size(); ++k) time[k] = time_[static_cast<std::size_t>(old_of_new[k])];
    time_.swap(time);
    rebuild();
  }
  // Every time less `by` (a clock rebase), the same operation as on the engine's copies.
  void shift(double by) {
    for (double& t : time_) t -= by;
    rebuild();
  }
  int top() const { return near_ == 0 ? first_never() : heap_[0].slot; }
  std::int32_t top_name() const { return near_ == 0 ? kNoName : heap_[0].name; }  // (named slots: kNoName if none)
  // With the heap empty every event is `never` (infinity).
  double top_time() const { return near_ == 0 ? std::numeric_limits<double>::infinity() : time_from_key(heap_[0].key); }
  double time_of(int slot) const { return time_[slot]; }
  void prefetch(int slot) const {  // a hint: the slot's entries, ahead of an update
    __builtin_prefetch(&time_[slot]);
    __builtin_prefetch(&place_[slot]);
    __builtin_prefetch(&next_[slot]);
    __builtin_prefetch(&prev_[slot]);
  }
  int size() const { return static_cast<int>(time_.size()); }
  bool check() const;  // order and bookkeeping, for tests and validate()
  // Sizes and times sane and check() true (state read from a file).
  bool consistent(int slots) const;
  template <class Archive>
  void serialize(Archive& a) {
    a.io(time_);
    if constexpr (Archive::reading) {
      named_ = false;
      ring_slots_ = 0;
      name_slots_by_index();
      rebuild();
    }
  }
  std::size_t memory_bytes() const;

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
    std::int32_t name;  // the slot's name: the order of ties
    std::int32_t slot;
  };
  Entry entry(int slot, double time) const { return {key_from_time(time), name(slot), slot}; }
  // Earlier time first, ties to the lower name; evaluated without branches (see sift_down).
  static bool less(const Entry& a, const Entry& b) { return (a.key < b.key) | ((a.key == b.key) & (a.name < b.name)); }
  static constexpr int kArity = 4;
  static int least_of_four(const Entry* h, int first);
  void sift_up(int pos, Entry e);
  void sift_down(int pos, Entry e);
  void heap_push(int slot);
  void heap_remove(int pos);

  // Lists: ring buckets 0 .. buckets()-1, then overflow, then never.
  int buckets() const { return static_cast<int>(mask_) + 1; }
  int overflow_list() const { return buckets(); }
  int never_list() const { return buckets() + 1; }
  std::int64_t bucket(double time) const;  // monotone in time
  void link(int slot, int list);
  void unlink(int slot);
  void place(int slot, std::int64_t k);  // into the heap or the list its time (of bucket k) belongs to
  void advance();                        // while the heap is empty and finite events exist: pour the next bucket
  void redistribute();                   // overflow events now within the ring's span move in
  void index_overflow();                 // the overflow's index made again from the list (no stale entries)
  void retune_if_needed();               // the width measured poor since the last rebuild: rebuild

  std::vector<double> time_;  // per slot
  bool named_ = false;        // named slots (else each slot is its own name)
  int ring_slots_ = 0;        // named slots: the events the ring is sized for
  // Per slot: its heap position (>= 0) or -1 - list, and its name, side by side: the heap's
  // updates write the position wherever they read the name (in two arrays, a domain's calendar
  // took one more cache miss per event at 10^6 disks).
  struct Place {
    std::int32_t loc;
    std::int32_t name;
  };
  std::vector<Place> place_;
  void name_slots_by_index();  // (unnamed) each slot its own name
  // Circular doubly linked lists, each through a sentinel node of its own (node size() + list):
  // linking and unlinking then take no branch on whether a list is empty.
  std::vector<std::int32_t> next_, prev_;  // per node: slots, then one sentinel per list
  int sentinel(int list) const { return size() + list; }
  int first_never() const;  // a slot of the never list (-1 if none)
  // The near heap: near_ entries, then at least kArity sentinels (later than any event), so a
  // node's four children can always be compared without a branch on how many there are.
  std::vector<Entry> heap_;
  int near_ = 0;
  static constexpr Entry kSentinel{~std::uint64_t{0}, 0x7fffffff, 0x7fffffff};
  std::uint64_t mask_ = 0;  // buckets - 1 (a power of two)
  double origin_ = 0, inv_width_ = 1;
  std::int64_t current_ = 0;       // the near heap holds every event of bucket <= current_
  std::int64_t overflow_min_ = 0;  // least bucket in the overflow list (if any), or less
  // An index of the overflow list: a min-heap by bucket, so that the events coming within the
  // ring's span are found without walking the whole list. Entries go stale when their slot
  // leaves the overflow or is placed again; they are skipped when popped and dropped when they
  // outnumber the live ones. (Walking the whole list instead costs a cache miss per entry in a
  // large box.)
  struct OverflowEntry {
    std::int64_t bucket;
    std::int32_t slot;
  };
  std::vector<OverflowEntry> overflow_index_;
  int ring_count_ = 0, overflow_count_ = 0;
  std::uint64_t updates_ = 0, steps_ = 0;  // since the last rebuild: updates, buckets stepped or entries moved
};

}  // namespace vp

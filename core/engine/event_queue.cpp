#include "core/engine/event_queue.hpp"

#include <algorithm>
#include <cmath>

namespace vp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Events per bucket the width aims at: fewer leaves more empty buckets to step over, more
// makes the near heap deeper. In a large box fewer buckets also keep more of the ring's list
// heads in cache: at 10^6 disks 4 gave 0.333 M collisions/s against 0.305 with 2 (8: 0.329,
// 16: 0.330; at 10^4 disks 1.438 against 1.430, 16: 1.414; medians of 5 alternating runs).
constexpr double kEventsPerBucket = 4.0;
// Ring buckets per slot: the ring spans kRingPerSlot * kEventsPerBucket typical horizons, so
// only a far tail of events waits in the overflow list. Each bucket's list head takes 8 bytes:
// 2 instead of 4 saves 17 bytes per disk at 10^6 disks (the ring rounds up to a power of two)
// for the same instructions and last-level misses per event at 10^4 and 10^6 (callgrind,
// bench/domains_callgrind.sh; docs/PERFORMANCE.md, session 23).
constexpr int kRingPerSlot = 2;
constexpr double kFar = 4611686018427387904.0;  // 2^62: bucket indices are clamped to +-2^62
constexpr std::int64_t kFarBucket = std::int64_t{1} << 62;
// A near heap deeper than this, or more buckets stepped (or overflow entries moved) than this
// many per update, since a rebuild at least one update per slot ago: the width is poor.
constexpr std::size_t kDeepHeap = 64;
constexpr std::uint64_t kStepsPerUpdate = 16;

// The overflow index's order: a min-heap by bucket (std::push_heap makes max-heaps).
struct LaterBucket {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    return a.bucket > b.bucket;
  }
} later_bucket;

}  // namespace

void EventQueue::reset(int slots) {
  time_.assign(static_cast<std::size_t>(std::max(slots, 0)), kInf);
  named_ = false;
  ring_slots_ = 0;
  name_slots_by_index();
  rebuild();
}

void EventQueue::name_slots_by_index() {
  place_.resize(time_.size());
  for (std::size_t k = 0; k < place_.size(); ++k) place_[k].name = static_cast<std::int32_t>(k);
}

void EventQueue::reset_named(int slots, int ring_slots) {
  time_.assign(static_cast<std::size_t>(std::max(slots, 0)), kInf);
  place_.assign(time_.size(), Place{0, kNoName});
  named_ = true;
  ring_slots_ = std::max(ring_slots, 1);
  rebuild();
}

void EventQueue::grow(int slots) {
  if (slots <= size()) return;
  time_.resize(static_cast<std::size_t>(slots), kInf);
  place_.resize(time_.size(), Place{0, kNoName});
  rebuild();  // (the lists' sentinels follow the slots)
}

void EventQueue::load_named(const std::vector<std::int32_t>& names, const std::vector<double>& times) {
  std::fill(time_.begin(), time_.end(), kInf);
  std::copy(times.begin(), times.end(), time_.begin());
  for (std::size_t k = 0; k < place_.size(); ++k) place_[k].name = k < names.size() ? names[k] : kNoName;
  rebuild();
}

// Truncation, not floor: monotone all the same (bucket 0 reaches a width below the origin
// too), and one conversion instead of a call into libm.
std::int64_t EventQueue::bucket(double time) const {
  const double b = (time - origin_) * inv_width_;
  if (!(b < kFar)) return kFarBucket;
  if (b < -kFar) return -kFarBucket;
  return static_cast<std::int64_t>(b);
}

void EventQueue::rebuild() {
  const int slots = size();
  const int ring_slots = named_ ? ring_slots_ : slots;
  std::uint64_t ring = 4;
  while (ring < static_cast<std::uint64_t>(kRingPerSlot) * static_cast<std::uint64_t>(ring_slots)) ring *= 2;
  mask_ = ring - 1;
  for (Place& p : place_) p.loc = 0;
  const std::size_t nodes = static_cast<std::size_t>(slots) + ring + 2;
  next_.resize(nodes);
  prev_.resize(nodes);
  for (std::size_t v = 0; v < nodes; ++v) next_[v] = prev_[v] = static_cast<std::int32_t>(v);  // every list empty
  // The heap and the overflow's index start small again: a start (every event placed before
  // the first width is known) or a poor width can have grown them to a slot each, 32 bytes per
  // disk held for the rest of the run.
  std::vector<Entry>(kArity + 1, kSentinel).swap(heap_);
  near_ = 0;
  ring_count_ = overflow_count_ = 0;
  overflow_min_ = kFarBucket;
  std::vector<OverflowEntry>().swap(overflow_index_);
  updates_ = steps_ = 0;
  // The width: the events at the front arrive at about (count / mean horizon) per unit time,
  // and the mean horizon of exponentially spread times is median / ln 2 (the median, unlike
  // the mean, ignores a far tail).
  std::vector<double> ahead;
  ahead.reserve(slots);
  double earliest = kInf;
  for (double t : time_)
    if (std::isfinite(t)) earliest = std::min(earliest, t);
  for (double t : time_)
    if (std::isfinite(t)) ahead.push_back(t - earliest);
  origin_ = std::isfinite(earliest) ? earliest : 0;
  double width = 0;
  if (!ahead.empty()) {
    auto mid = ahead.begin() + static_cast<std::ptrdiff_t>(ahead.size() / 2);
    std::nth_element(ahead.begin(), mid, ahead.end());
    width = kEventsPerBucket * (*mid / std::log(2.0)) / static_cast<double>(ahead.size());
  }
  // Any positive width is correct; this one only when the times give none (all equal).
  if (!(width > 0) || !std::isfinite(1 / width)) width = std::max(1.0, std::fabs(origin_)) * 1e-9;
  inv_width_ = 1 / width;
  current_ = 0;
  for (int s = 0; s < slots; ++s) place(s, bucket(time_[s]));
  advance();
  updates_ = steps_ = 0;
}

void EventQueue::update(int slot, double time) {
  time_[slot] = time;
  const int loc = place_[slot].loc;
  const std::int64_t k = bucket(time);
  if (loc >= 0) {
    if (k <= current_ && time != kInf) {  // stays in the near heap: restore its order
      const Entry e = entry(slot, time);
      if (less(e, heap_[loc]))
        sift_up(loc, e);
      else
        sift_down(loc, e);
      return;
    }
    heap_remove(loc);
  } else {
    unlink(slot);
  }
  place(slot, k);
  if (near_ == 0) advance();
  ++updates_;
  retune_if_needed();
}

void EventQueue::retune_if_needed() {
  if (updates_ < static_cast<std::uint64_t>(size())) return;  // a rebuild costs O(slots): amortised O(1)
  if (static_cast<std::size_t>(near_) > kDeepHeap || steps_ > kStepsPerUpdate * updates_) rebuild();
}

void EventQueue::place(int slot, std::int64_t k) {
  if (time_[slot] == kInf) {
    link(slot, never_list());
  } else if (k <= current_) {
    heap_push(slot);
  } else if (k - current_ <= static_cast<std::int64_t>(mask_)) {
    link(slot, static_cast<int>(static_cast<std::uint64_t>(k) & mask_));
    ++ring_count_;
  } else {
    link(slot, overflow_list());
    ++overflow_count_;
    overflow_min_ = std::min(overflow_min_, k);
    overflow_index_.push_back({k, slot});
    std::push_heap(overflow_index_.begin(), overflow_index_.end(), later_bucket);
    // events re-predicted while in the overflow leave stale entries: bound them (amortised O(1))
    if (overflow_index_.size() > 2 * static_cast<std::size_t>(overflow_count_) + 64) index_overflow();
  }
}

void EventQueue::advance() {
  while (near_ == 0) {
    if (ring_count_ == 0) {
      if (overflow_count_ == 0) return;  // nothing left but `never`
      current_ = overflow_min_ - 1;      // jump over the empty ring to the overflow's first bucket
    }
    ++current_;
    ++steps_;
    if (overflow_count_ > 0 && overflow_min_ - current_ <= static_cast<std::int64_t>(mask_)) redistribute();
    const int list = static_cast<int>(static_cast<std::uint64_t>(current_) & mask_);
    // Every member is of bucket current_ (the ring spans fewer buckets than it has): all go.
    const int end = sentinel(list);
    for (int s = next_[end]; s != end; s = next_[s]) {
      --ring_count_;
      heap_push(s);
    }
    next_[end] = prev_[end] = end;
  }
}

void EventQueue::redistribute() {
  while (!overflow_index_.empty() && overflow_index_.front().bucket - current_ <= static_cast<std::int64_t>(mask_)) {
    const OverflowEntry e = overflow_index_.front();
    std::pop_heap(overflow_index_.begin(), overflow_index_.end(), later_bucket);
    overflow_index_.pop_back();
    ++steps_;
    // stale: the slot has left the overflow since, or sits there with another time
    if (place_[e.slot].loc != -1 - overflow_list() || bucket(time_[e.slot]) != e.bucket) continue;
    unlink(e.slot);
    place(e.slot, e.bucket);
  }
  if (overflow_index_.size() > 2 * static_cast<std::size_t>(overflow_count_) + 64) index_overflow();
  overflow_min_ = overflow_index_.empty() ? kFarBucket : overflow_index_.front().bucket;
}

void EventQueue::index_overflow() {
  overflow_index_.clear();
  const int end = sentinel(overflow_list());
  for (int s = next_[end]; s != end; s = next_[s]) overflow_index_.push_back({bucket(time_[s]), s});
  std::make_heap(overflow_index_.begin(), overflow_index_.end(), later_bucket);
}

void EventQueue::link(int slot, int list) {
  const int end = sentinel(list), first = next_[end];
  next_[slot] = first;
  prev_[slot] = end;
  prev_[first] = slot;
  next_[end] = slot;
  place_[slot].loc = -1 - list;
}

void EventQueue::unlink(int slot) {
  const int list = -1 - place_[slot].loc;
  const int before = prev_[slot], after = next_[slot];
  next_[before] = after;
  prev_[after] = before;
  ring_count_ -= list < buckets();
  overflow_count_ -= list == overflow_list();
}

int EventQueue::first_never() const {
  if (time_.empty()) return -1;
  const int end = sentinel(never_list()), first = next_[end];
  return first == end ? -1 : first;
}

void EventQueue::heap_push(int slot) {
  const int pos = near_++;
  if (static_cast<std::size_t>(near_ + kArity) > heap_.size()) heap_.resize(2 * heap_.size() + kArity, kSentinel);
  sift_up(pos, entry(slot, time_[slot]));
}

void EventQueue::heap_remove(int pos) {
  const Entry last = heap_[--near_];
  heap_[near_] = kSentinel;
  if (pos == near_) return;
  if (pos > 0 && less(last, heap_[(pos - 1) / kArity]))
    sift_up(pos, last);
  else
    sift_down(pos, last);
}

void EventQueue::sift_up(int pos, Entry e) {
  while (pos > 0) {
    const int parent = (pos - 1) / kArity;
    if (!less(e, heap_[parent])) break;
    heap_[pos] = heap_[parent];
    place_[heap_[pos].slot].loc = pos;
    pos = parent;
  }
  heap_[pos] = e;
  place_[e.slot].loc = pos;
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
  Entry* h = heap_.data();
  for (;;) {
    const int first = kArity * pos + 1;
    if (first >= near_) break;
    const int child = least_of_four(h, first);  // sentinels past near_ never win
    if (!less(h[child], e)) break;
    h[pos] = h[child];
    place_[h[pos].slot].loc = pos;
    pos = child;
  }
  h[pos] = e;
  place_[e.slot].loc = pos;
}

bool EventQueue::check() const {
  const int slots = size();
  const std::size_t nodes = time_.size() + static_cast<std::size_t>(buckets()) + 2;
  if (place_.size() != time_.size() || next_.size() != nodes || prev_.size() != nodes) return false;
  for (int s = 0; s < slots && !named_; ++s)
    if (place_[static_cast<std::size_t>(s)].name != s) return false;
  // The near heap: in order, each entry's key its slot's time, every bucket <= current_.
  if (near_ < 0 || heap_.size() < static_cast<std::size_t>(near_) + kArity) return false;
  for (std::size_t p = static_cast<std::size_t>(near_); p < heap_.size(); ++p)
    if (heap_[p].key != kSentinel.key || heap_[p].slot != kSentinel.slot || heap_[p].name != kSentinel.name)
      return false;
  for (std::size_t p = 0; p < static_cast<std::size_t>(near_); ++p) {
    const Entry& e = heap_[p];
    if (e.slot < 0 || e.slot >= slots || place_[e.slot].loc != static_cast<int>(p) || e.name != name(e.slot))
      return false;
    if (e.key != key_from_time(time_[e.slot]) || time_[e.slot] == kInf || bucket(time_[e.slot]) > current_)
      return false;
    if (p > 0 && less(e, heap_[(p - 1) / kArity])) return false;
  }
  // The lists: linked both ways, each member where its time belongs.
  std::size_t listed = 0;
  int ring = 0, overflow = 0;
  for (int list = 0; list <= never_list(); ++list) {
    const int end = sentinel(list);
    if (next_[end] < 0 || next_[end] >= static_cast<int>(nodes) || prev_[next_[end]] != end) return false;
    int before = end;
    for (int s = next_[end]; s != end; before = s, s = next_[s]) {
      if (s < 0 || s >= slots || place_[s].loc != -1 - list || prev_[s] != before || ++listed > time_.size())
        return false;
      const double t = time_[s];
      const std::int64_t k = bucket(t);
      if (list == never_list()) {
        if (t != kInf) return false;
      } else if (t == kInf || std::isnan(t)) {
        return false;
      } else if (list == overflow_list()) {
        if (k - current_ <= static_cast<std::int64_t>(mask_) || k < overflow_min_) return false;
        ++overflow;
      } else {
        if (k <= current_ || k - current_ > static_cast<std::int64_t>(mask_) ||
            (static_cast<std::uint64_t>(k) & mask_) != static_cast<std::uint64_t>(list))
          return false;
        ++ring;
      }
    }
    if (prev_[end] != before) return false;
  }
  if (listed + static_cast<std::size_t>(near_) != time_.size() || ring != ring_count_ || overflow != overflow_count_)
    return false;
  return near_ > 0 || ring + overflow == 0;  // the earliest finite event is at hand
}

bool EventQueue::consistent(int slots) const {
  if (time_.size() != static_cast<std::size_t>(slots)) return false;
  for (double t : time_)
    if (std::isnan(t)) return false;
  return check();
}

std::size_t EventQueue::memory_bytes() const {
  return time_.capacity() * sizeof(double) + place_.capacity() * sizeof(Place) +
         (next_.capacity() + prev_.capacity()) * sizeof(std::int32_t) + heap_.capacity() * sizeof(Entry) +
         overflow_index_.capacity() * sizeof(OverflowEntry);
}

}  // namespace vp

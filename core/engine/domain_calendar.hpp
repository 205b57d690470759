// A domain's calendar (region by region, EngineTuning::domains_x/z): the event calendar of the
// bodies in the domain's cells only, their slots named by the bodies' own (global) slots, so
// that its order, ties included, is the one a calendar of every body gives.
//
// Why not a calendar of every body per domain, at never outside it: each held a slot, four
// list nodes of its ring and a share of every rebuild and shift per body of the whole box, so
// 8 domains took 2.9 times the memory of the sequential engine (667 bytes per disk at 2 x 10^5
// disks, 232 sequentially). Here a body holds a slot only in the calendar of its domain, and
// only while its time is finite; a body's place in its domain's calendar is kept in an array
// of all bodies that the domains share (each entry written only by the domain that holds the
// body, and handed over with it: Engine::set_domain_slot_time).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/engine/event_queue.hpp"

namespace vp {

class alignas(64) DomainCalendar {
 public:
  // Empty, sharing `local_of` (one entry per body, -1 where no domain holds it), its ring
  // sized for `expected` bodies and room for an eighth more (it grows by a quarter when full).
  void reset(std::vector<std::int32_t>* local_of, int expected);
  // The body's time: taken in if finite and not yet held, let go if infinite (never). A body
  // is updated only in the calendar of its domain, and only once the calendar of the domain
  // it left has let it go (so its place, if any, is in this calendar: not checked here, for
  // the cache line it would cost each update; check() checks it).
  void update(int body, double time);
  // The first body (the largest int if none has a finite time) and its time.
  int top() const;
  double top_time() const { return queue_.top_time(); }
  bool holds(int body) const {
    const std::int32_t k = (*local_of_)[static_cast<std::size_t>(body)];
    return k >= 0 && k < queue_.size() && queue_.name(k) == body;
  }
  double time_of(int body) const {  // infinite if not held
    return holds(body) ? queue_.time_of((*local_of_)[static_cast<std::size_t>(body)])
                       : std::numeric_limits<double>::infinity();
  }
  void prefetch(int body) const {
    const std::int32_t k = (*local_of_)[static_cast<std::size_t>(body)];
    if (k >= 0 && k < queue_.size()) queue_.prefetch(k);
  }
  void rebuild() { queue_.rebuild(); }
  void shift(double by) { queue_.shift(by); }
  // The bodies renamed (the engine's memory order: body b becomes new_of_old[b]), and their
  // slots dealt out again in the order of their new names, so that bodies near each other in
  // memory have their slots near each other too (slots taken from the free list as bodies come
  // in lie anywhere: at 10^6 disks that cost 2.3 more cache misses per event). `local_of` must
  // be all -1 before the domains' calendars are renamed: each writes its own bodies' places.
  void rename(const std::vector<int>& new_of_old);
  int held() const { return queue_.size() - static_cast<int>(free_.size()); }
  // Order and bookkeeping: the queue's own, and every held slot's body pointing back to it.
  bool check() const;
  std::size_t memory_bytes() const { return queue_.memory_bytes() + free_.capacity() * sizeof(int); }

 private:
  EventQueue queue_;
  std::vector<std::int32_t>* local_of_ = nullptr;
  std::vector<int> free_;  // slots named by no body
  int expected_ = 1;       // the bodies the ring is sized for
};

}  // namespace vp

// Region by region (EngineTuning::domains_x/z): the bulk box's grid cut into domains
// (core/engine/domains.hpp), each with its own calendar.
//
// advance_to runs each domain's private events (every cell they involve deep inside the
// domain) one domain after another, each domain in its own time order, up to its first event
// near a boundary; of those, the earliest in the global order is processed, and again. Private
// events of different domains read and write nothing in common, so they commute with each
// other and with every near event of another domain: the trajectory is the sequential one.
// One case needs repair: a domain's private events may have run past a near event that a
// chain of near events (from another domain, in no time at all: hard disks give no lookahead)
// has just created in it. If that near event reaches the depth the private events read, the
// domain's private events after it are undone from their undo records and processed again;
// else it commutes with them too. Records before the global order's head are final.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/engine/contact.hpp"
#include "core/engine/engine.hpp"

namespace vp {

void Engine::reset_calendars() {
  if (!by_domains_) {
    queue_.reset(scene_.n + 1);
    return;
  }
  const GridShape& gs = grid_.shape();
  try {
    domain_map_ = DomainMap(gs.nx, gs.nz, tuning_.domains_x, tuning_.domains_z);
  } catch (const std::invalid_argument& e) {
    throw EngineError(e.what());
  }
  const auto k = static_cast<std::size_t>(domain_map_.domains());
  domain_queues_.resize(k);
  for (EventQueue& q : domain_queues_) q.reset(scene_.n + 1);
  undo_.assign(k, {});
  undo_first_.assign(k, 0);
  private_clock_.assign(k, now_);
}

void Engine::rebuild_calendars() {
  if (!by_domains_) {
    queue_.rebuild();
    return;
  }
  for (EventQueue& q : domain_queues_) q.rebuild();
}

void Engine::leave_domain(int i, int old_cell) {
  const int from = domain_map_.domain_of(old_cell);
  if (from != domain_map_.domain_of(grid_.cell_of(i))) domain_queues_[static_cast<std::size_t>(from)].update(i, kNever);
}

Engine::Key Engine::domain_head(int domain) {
  const EventQueue& q = domain_queues_[static_cast<std::size_t>(domain)];
  return {q.top_time(), q.top()};
}

// The first event in the global order: out-of-date tops renewed in that order, as settle()
// does with one calendar (a renewal reads no other slot, but the events before it must be
// done first: so never past the global head).
Engine::Key Engine::global_head() {
  for (;;) {
    Key head{kNever, std::numeric_limits<int>::max()};
    for (int d = 0; d < domain_map_.domains(); ++d) head = std::min(head, domain_head(d));
    if (!(head.time < kNever) || !is_stale(head.slot)) return head;
    ++counters_.stale;
    renew_stale(head.slot, head.time);
  }
}

namespace {

// The cell a disk in `cell` crosses into through `side` (the bulk box: periodic both ways).
int crossed_cell(const Grid& grid, int cell, int side) {
  const GridShape& gs = grid.shape();
  int col = grid.column(cell), row = grid.row(cell);
  switch (side) {
    case side_right:
      col = col + 1 == gs.nx ? 0 : col + 1;
      break;
    case side_left:
      col = col == 0 ? gs.nx - 1 : col - 1;
      break;
    case side_up:
      row = row + 1 == gs.nz ? 0 : row + 1;
      break;
    default:
      row = row == 0 ? gs.nz - 1 : row - 1;
      break;
  }
  return grid.cell(col, row);
}

// The cells an event of `slot` involves: its disk's, and its partner's or the one it crosses
// into. A renewal of an out-of-date prediction involves fewer; counting them keeps the test
// on the safe side.
int event_cells(const Grid& grid, const Event& e, int slot, int cells[2]) {
  cells[0] = grid.cell_of(slot);
  if (e.kind == EventKind::disk_disk) {
    cells[1] = grid.cell_of(e.partner);
    return 2;
  }
  if (e.kind == EventKind::cell_crossing) {
    cells[1] = crossed_cell(grid, cells[0], e.side);
    return 2;
  }
  return 1;
}

}  // namespace

bool Engine::event_is_private(int slot) const {
  int cells[2];
  const int count = event_cells(grid_, events_[static_cast<std::size_t>(slot)], slot, cells);
  for (int k = 0; k < count; ++k)
    if (!domain_map_.private_cell(cells[k])) return false;
  return true;
}

void Engine::save_undo(int domain, const Key& key) {
  std::vector<Undo>& log = undo_[static_cast<std::size_t>(domain)];
  log.emplace_back();
  Undo& u = log.back();
  u.key = key;
  const Event& e = events_[static_cast<std::size_t>(key.slot)];
  u.bodies = e.kind == EventKind::disk_disk ? 2 : 1;
  u.body[0] = key.slot;
  u.body[1] = e.partner;
  for (int b = 0; b < u.bodies; ++b) {
    const auto i = static_cast<std::size_t>(u.body[b]);
    u.record[b] = disk_[i];
    u.event[b] = events_[i];
    u.best[b] = best_pair_[i];
  }
  const bool crossing = e.kind == EventKind::cell_crossing;
  u.old_cell = crossing ? grid_.cell_of(key.slot) : -1;
  u.old_slot = crossing ? grid_.slot_of(key.slot) : -1;
  u.counters = counters_;
  u.last_time = private_clock_[static_cast<std::size_t>(domain)];
  domain_stats_.undo_records_max = std::max<std::uint64_t>(domain_stats_.undo_records_max,
                                                           log.size() - undo_first_[static_cast<std::size_t>(domain)]);
}

void Engine::run_private(int domain, double limit) {
  const auto d = static_cast<std::size_t>(domain);
  for (;;) {
    const Key key = domain_head(domain);
    if (!(key.time < limit) || !event_is_private(key.slot)) return;
    save_undo(domain, key);
    if (!is_stale(key.slot)) {
      if (key.time < private_clock_[d]) clock_failure(key.slot, key.time);
      private_clock_[d] = key.time;
    }
    process_head(key);
    Counters& c = undo_[d].back().counters;  // from the counts before to what the event added
    c.events = counters_.events - c.events;
    c.pair = counters_.pair - c.pair;
    c.crossings = counters_.crossings - c.crossings;
    c.stale = counters_.stale - c.stale;
    c.tc_elastic = counters_.tc_elastic - c.tc_elastic;
    ++domain_stats_.private_events;
  }
}

void Engine::roll_back(int domain, const Key& key) {
  const auto d = static_cast<std::size_t>(domain);
  std::vector<Undo>& log = undo_[d];
  if (log.size() == undo_first_[d] || !(key < log.back().key)) return;
  ++domain_stats_.conflicts;
  while (log.size() > undo_first_[d] && key < log.back().key) {
    const Undo& u = log.back();
    if (u.old_cell >= 0) grid_.move_back(u.body[0], u.old_cell, u.old_slot);
    for (int b = u.bodies - 1; b >= 0; --b) {
      const auto i = static_cast<std::size_t>(u.body[b]);
      disk_[i] = u.record[b];
      events_[i] = u.event[b];
      best_pair_[i] = u.best[b];
      sync(u.body[b]);
      slot_queue(u.body[b]).update(u.body[b], events_[i].time);
    }
    counters_.events -= u.counters.events;
    counters_.pair -= u.counters.pair;
    counters_.crossings -= u.counters.crossings;
    counters_.stale -= u.counters.stale;
    counters_.tc_elastic -= u.counters.tc_elastic;
    private_clock_[d] = u.last_time;
    ++domain_stats_.rolled_back;
    log.pop_back();
  }
}

// Records before `settled` (the global order's head) can no longer be undone: every event
// still to come is later.
void Engine::trim_logs(const Key& settled) {
  for (std::size_t d = 0; d < undo_.size(); ++d) {
    std::vector<Undo>& log = undo_[d];
    std::size_t& first = undo_first_[d];
    while (first < log.size() && log[first].key < settled) ++first;
    if (first == log.size()) {
      log.clear();
      first = 0;
    } else if (first > 4096 && 2 * first > log.size()) {
      log.erase(log.begin(), log.begin() + static_cast<std::ptrdiff_t>(first));
      first = 0;
    }
  }
}

void Engine::advance_by_regions(double time) {
  for (;;) {
    const double target = std::nextafter(time, kNever);  // every key with time <= `time`
    const double limit = std::min(target, schedule_limit());
    ++domain_stats_.windows;
    for (std::size_t d = 0; d < private_clock_.size(); ++d) private_clock_[d] = now_;
    near_clock_ = now_;
    for (;;) {
      for (int d = 0; d < domain_map_.domains(); ++d) run_private(d, limit);
      Key head{kNever, std::numeric_limits<int>::max()};
      for (int d = 0; d < domain_map_.domains(); ++d) head = std::min(head, domain_head(d));
      if (!(head.time < limit)) break;
      // A near event. The domain of each of its cells deep enough to be read by private
      // events undoes those that ran past it.
      int cells[2];
      const int count = event_cells(grid_, events_[static_cast<std::size_t>(head.slot)], head.slot, cells);
      for (int k = 0; k < count; ++k)
        if (domain_map_.depth_of(cells[k]) >= kPrivateDepth - 1) roll_back(domain_map_.domain_of(cells[k]), head);
      for (int d = 0; tuning_.undo_always && d < domain_map_.domains(); ++d) roll_back(d, head);
      if (!is_stale(head.slot)) {
        if (head.time < near_clock_) clock_failure(head.slot, head.time);
        near_clock_ = head.time;
      }
      process_head(head);
      ++domain_stats_.near_events;
      trim_logs(head);
    }
    now_ = *std::max_element(private_clock_.begin(), private_clock_.end());
    now_ = std::max(now_, near_clock_);
    trim_logs(Key{kNever, std::numeric_limits<int>::max()});
    // As the sequential loop: out-of-date tops renewed up to the next event, the schedule's
    // rebase and renumbering before it if it is due and not past the target.
    const Key head = global_head();
    if (!(head.time <= time)) return;
    const std::uint64_t epoch_before = epoch();
    keep_time_schedule();
    if (epoch() != epoch_before) time -= last_shift_;
  }
}

}  // namespace vp

// Region by region (EngineTuning::domains_x/z, domain_threads): the bulk box's grid cut into
// domains (core/engine/domains.hpp), each with its own calendar; the argument that the
// trajectory is the sequential one is in docs/MODEL.md section 6.
//
// Each thread runs its domains in turn: a domain's private events (every cell they involve
// deep inside it) in its own time order, up to its first event near a boundary; a near event
// only once it comes before every other domain's published head, so near events go one at a
// time in the global order, whichever thread holds them. Private events of different domains
// read and write nothing in common, so they commute with each other and with every event of
// another domain. One case needs repair: a domain's private events may have run past a near
// event that a chain from another domain (in no time at all: hard disks give no lookahead) has
// just created in it. If that event reaches the depth private events read, the domain's
// private events after it are undone from their records and run again; else it commutes
// with them too. Records before every domain's head are final.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/engine/contact.hpp"
#include "core/engine/engine.hpp"

namespace vp {

namespace {

void add_counts(Counters& into, const Counters& c) {
  into.events += c.events;
  into.pair += c.pair;
  into.crossings += c.crossings;
  into.stale += c.stale;
  into.tc_elastic += c.tc_elastic;
}

void add_stats(DomainStats& into, const DomainStats& s) {
  into.private_events += s.private_events;
  into.near_events += s.near_events;
  into.conflicts += s.conflicts;
  into.rolled_back += s.rolled_back;
  into.idle_rounds += s.idle_rounds;
  into.idle_seconds += s.idle_seconds;
  into.undo_records_max = std::max(into.undo_records_max, s.undo_records_max);
}

}  // namespace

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
  domain_sync_ = std::vector<DomainSync>(k);
  domain_slot_of_.assign(static_cast<std::size_t>(scene_.n) + 1, -1);
  const int expected = (scene_.n + 1) / static_cast<int>(k) + 1;  // a domain's share of the bodies
  for (DomainCalendar& q : domain_queues_) q.reset(&domain_slot_of_, expected);
  domain_run_ = std::vector<DomainRun>(k);
}

void Engine::deal_calendar() {
  const EventQueue read = std::move(queue_);
  queue_ = EventQueue{};
  reset_calendars();
  for (int slot = 0; slot <= scene_.n; ++slot)
    domain_queues_[static_cast<std::size_t>(slot_domain(slot))].update(slot, read.time_of(slot));
  rebuild_calendars();
}

void Engine::rebuild_calendars() {
  if (!by_domains_) {
    queue_.rebuild();
    return;
  }
  for (DomainCalendar& q : domain_queues_) q.rebuild();
}

void Engine::leave_domain(int i, int old_cell) {
  const int from = domain_map_.domain_of(old_cell);
  if (from != domain_map_.domain_of(grid_.cell_of(i))) domain_queues_[static_cast<std::size_t>(from)].update(i, kNever);
}

Engine::Key Engine::domain_head(int domain) {
  const DomainCalendar& q = domain_queues_[static_cast<std::size_t>(domain)];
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
  // The disk's own cell first: a disk near a boundary may have its prediction made at this
  // moment by another domain's event (a partner), which only ever makes it near.
  const int cell = grid_.cell_of(slot);
  if (!domain_map_.private_cell(cell)) return false;
  const Event& e = events_[static_cast<std::size_t>(slot)];
  switch (e.kind) {
    case EventKind::disk_disk: {
      // An out-of-date pair may name a partner that has flown on into another domain (its
      // count, and so the event's fate, that domain's business): private only at home.
      const int partner_cell = grid_.cell_of(e.partner);
      return domain_map_.private_cell(partner_cell) &&
             domain_map_.domain_of(partner_cell) == domain_map_.domain_of(cell);
    }
    case EventKind::cell_crossing:
      return domain_map_.private_crossing(cell, e.side);
    default:
      return true;
  }
}

// The event at `key` in a thread's lane: an out-of-date prediction renewed from its own time,
// else the event processed, the clock watchdog on `clock` (the domain's private clock, or the
// lane's clock of near events).
inline void Engine::run_in_lane(const Key& key, double& clock, Lane& lane) {
  if (is_stale(key.slot)) {
    ++lane.counters.stale;
    renew_stale(key.slot, key.time);
    return;
  }
  if (key.time < clock) clock_failure(key.slot, key.time, clock);
  clock = key.time;
  process_in_lane(key.slot, lane.counters);
}

void Engine::save_undo(int domain, const Key& key, Lane& lane) {
  DomainRun& run = domain_run_[static_cast<std::size_t>(domain)];
  std::vector<Undo>& log = run.undo;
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
  u.last_time = run.private_clock;
  lane.stats.undo_records_max = std::max<std::uint64_t>(lane.stats.undo_records_max, log.size() - run.undo_first);
}

void Engine::run_private(int domain, double limit, Lane& lane) {
  DomainRun& run = domain_run_[static_cast<std::size_t>(domain)];
  // A private event earlier than every other domain's published head can never be overtaken
  // (whatever another domain posts here comes after its own events, so after that head): it
  // needs no undo record. (The heads only rise while this runs, so one look is enough.)
  double overtakable_from = kNever;
  for (int c = 0; c < domain_map_.domains(); ++c)
    if (c != domain) overtakable_from = std::min(overtakable_from, published(c).time);
  for (;;) {
    // Published after every event: a near event of another domain waits only for this
    // domain's head to pass it, not for the end of the run.
    const Key key = publish(domain);
    if (!(key.time < limit) || !event_is_private(key.slot)) return;
    const bool recorded = !(key.time < overtakable_from);
    if (recorded) save_undo(domain, key, lane);
    const Counters before = lane.counters;
    run_in_lane(key, run.private_clock, lane);
    const Counters& after = lane.counters;  // an event adds at most one to each count
    if (recorded)
      run.undo.back().counted = static_cast<std::uint8_t>(
          (after.events - before.events) | (after.pair - before.pair) << 1 | (after.crossings - before.crossings) << 2 |
          (after.stale - before.stale) << 3 | (after.tc_elastic - before.tc_elastic) << 4);
    ++lane.stats.private_events;
  }
}

void Engine::roll_back(int domain, const Key& key, Lane& lane) {
  const auto d = static_cast<std::size_t>(domain);
  DomainRun& run = domain_run_[d];
  std::vector<Undo>& log = run.undo;
  if (log.size() == run.undo_first || !(key < log.back().key)) return;
  ++lane.stats.conflicts;
  while (log.size() > run.undo_first && key < log.back().key) {
    const Undo& u = log.back();
    if (u.old_cell >= 0) grid_.move_back(u.body[0], u.old_cell, u.old_slot);
    for (int b = u.bodies - 1; b >= 0; --b) {
      const auto i = static_cast<std::size_t>(u.body[b]);
      disk_[i] = u.record[b];
      events_[i] = u.event[b];
      best_pair_[i] = u.best[b];
      sync(u.body[b]);
      domain_queues_[d].update(u.body[b], events_[i].time);  // (private events' disks stay in their domain)
    }
    lane.counters.events -= u.counted & 1u;
    lane.counters.pair -= u.counted >> 1 & 1u;
    lane.counters.crossings -= u.counted >> 2 & 1u;
    lane.counters.stale -= u.counted >> 3 & 1u;
    lane.counters.tc_elastic -= u.counted >> 4 & 1u;
    run.private_clock = u.last_time;
    ++lane.stats.rolled_back;
    log.pop_back();
  }
  // Every private event after `key` is undone (the loop above stops at the first before it):
  // so are its collisions' sums.
  std::vector<PairSum>& sums = run.pair_sums;
  sums.erase(std::remove_if(sums.begin(), sums.end(), [&key](const PairSum& p) { return key < p.key; }), sums.end());
}

// Records before `settled` (no domain has an event still to come before it) can no longer be
// undone. Each thread trims its own domains' records.
void Engine::trim_logs(const Key& settled, int first_domain, int stride) {
  for (auto d = static_cast<std::size_t>(first_domain); d < domain_run_.size(); d += static_cast<std::size_t>(stride)) {
    std::vector<Undo>& log = domain_run_[d].undo;
    std::size_t& first = domain_run_[d].undo_first;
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

// ---- the domains' exchange ------------------------------------------------------------
// Each domain publishes its head: a lower bound on the key of every event it has still to
// process (its calendar's first, and what other domains have posted to it). A near event is
// processed only when it comes before every other domain's published head, so near events go
// one at a time in the global order; what one does to another domain's calendar (a partner's
// prediction, a disk crossing in) is posted to that domain, lowering its published head at
// once, and taken into its calendar by its own thread.

namespace {
thread_local int t_current_domain = -1;  // the domain whose event this thread is processing
}  // namespace

void Engine::set_domain_slot_time(int slot, double time) {
  const int d = slot_domain(slot);
  if (d == t_current_domain || t_current_domain < 0) {  // its own domain, or no window running
    domain_queues_[static_cast<std::size_t>(d)].update(slot, time);
    return;
  }
  DomainSync& sync = domain_sync_[static_cast<std::size_t>(d)];
  const std::lock_guard<std::mutex> lock(sync.mutex);
  if (posting_)
    sync.posted.push_back({time, slot});
  else
    domain_queues_[static_cast<std::size_t>(d)].update(slot, time);
  const Key posted{time, slot};
  if (posted < sync.read()) sync.write(posted);
}

void Engine::prefetch_domain_slot(int slot) const {
  const int d = slot_domain(slot);
  if (d == t_current_domain || t_current_domain < 0) domain_queues_[static_cast<std::size_t>(d)].prefetch(slot);
}

Engine::Key Engine::publish(int domain) {
  DomainSync& sync = domain_sync_[static_cast<std::size_t>(domain)];
  if (!posting_) {  // (one thread: nothing posted)
    const Key head = domain_head(domain);
    sync.write(head);
    return head;
  }
  const std::lock_guard<std::mutex> lock(sync.mutex);
  DomainCalendar& q = domain_queues_[static_cast<std::size_t>(domain)];
  for (const Key& p : sync.posted) q.update(p.slot, p.time);
  sync.posted.clear();
  const Key head = domain_head(domain);
  sync.write(head);
  return head;
}

Engine::Key Engine::published(int domain) {
  return domain_sync_[static_cast<std::size_t>(domain)].read();
}

Engine::Key Engine::DomainSync::read() const {
  for (;;) {
    const std::uint64_t before = version.load(std::memory_order_acquire);
    if (before & 1) continue;
    const Key k{time.load(std::memory_order_relaxed), slot.load(std::memory_order_relaxed)};
    std::atomic_thread_fence(std::memory_order_acquire);
    if (version.load(std::memory_order_relaxed) == before) return k;
  }
}

void Engine::DomainSync::write(const Key& k) {
  const std::uint64_t v = version.load(std::memory_order_relaxed);
  version.store(v + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  time.store(k.time, std::memory_order_relaxed);
  slot.store(k.slot, std::memory_order_relaxed);
  version.store(v + 2, std::memory_order_release);
}

// The near event `head` of `domain`, if it comes first in the global order now: before every
// other domain's published head, and no post has come in since the domain's own was taken.
bool Engine::near_event_first(int domain, const Key& head) {
  for (int c = 0; c < domain_map_.domains(); ++c)
    if (c != domain && !(head < published(c))) return false;
  DomainSync& sync = domain_sync_[static_cast<std::size_t>(domain)];
  const std::lock_guard<std::mutex> lock(sync.mutex);
  return sync.posted.empty() && !(sync.read() < head);
}

void Engine::process_near(int domain, const Key& head, int first, int stride, Lane& lane) {
  // If one of the event's cells in its own domain lies deep enough to be read by private
  // events, the domain undoes those that ran past it. (Its cells in another domain: a partner
  // or the cell it crosses into, at depth 0 there; or an out-of-date pair's partner that has
  // flown on, which its renewal does not read.)
  int cells[2];
  const int count = event_cells(grid_, events_[static_cast<std::size_t>(head.slot)], head.slot, cells);
  for (int k = 0; k < count; ++k)
    if (domain_map_.domain_of(cells[k]) == domain && domain_map_.depth_of(cells[k]) >= kPrivateDepth - 1) {
      roll_back(domain, head, lane);
      break;
    }
  // (The test of the undo: every domain of this thread undoes all it can.)
  for (int d = first; tuning_.undo_always && d < domain_map_.domains(); d += stride) roll_back(d, head, lane);
  run_in_lane(head, lane.near_clock, lane);
  ++lane.stats.near_events;
}

// One thread's share of a window: domains first, first + stride, ... until no domain has an
// event before `limit`.
void Engine::run_domains(int first, int stride, double limit, Lane& lane) {
  const int domains = domain_map_.domains();
  // The time spent waiting, from the first round without progress to the next with it (two
  // clock reads per wait, none per round).
  using Clock = std::chrono::steady_clock;
  Clock::time_point idle_since;
  bool idle = false;
  auto end_wait = [&] {
    if (idle) lane.stats.idle_seconds += std::chrono::duration<double>(Clock::now() - idle_since).count();
    idle = false;
  };
  for (;;) {
    if (abort_.load(std::memory_order_relaxed)) return end_wait();
    bool own_below = false, progress = false;
    for (int d = first; d < domains; d += stride) {
      t_current_domain = d;
      publish(d);
      const std::uint64_t before = lane.stats.private_events;
      run_private(d, limit, lane);
      progress |= lane.stats.private_events != before;
      const Key head = publish(d);
      if (!(head.time < limit)) continue;
      own_below = true;
      if (event_is_private(head.slot) || !near_event_first(d, head)) continue;
      process_near(d, head, first, stride, lane);
      publish(d);
      progress = true;
    }
    Key settled{kNever, std::numeric_limits<int>::max()};
    for (int c = 0; c < domains; ++c) settled = std::min(settled, published(c));
    if (!own_below && !(settled.time < limit)) return end_wait();
    trim_logs(settled, first, stride);
    if (progress) {
      end_wait();
      continue;
    }
    if (!idle) idle_since = Clock::now();
    idle = true;
    ++lane.stats.idle_rounds;
    std::this_thread::yield();
  }
}

// The sums in the global order, as one calendar adds them: each domain's list sorted by key
// (near and private events ran in an order the threads' timing chose), the lists merged.
// The tally is then the sequential engine's, bit for bit, for every cut and thread count.
void Engine::commit_pair_sums() {
  auto by_key = [](const PairSum& a, const PairSum& b) { return a.key < b.key; };
  const std::size_t domains = domain_run_.size();
  std::vector<std::size_t> next(domains, 0);
  for (DomainRun& run : domain_run_)
    if (!std::is_sorted(run.pair_sums.begin(), run.pair_sums.end(), by_key))
      std::sort(run.pair_sums.begin(), run.pair_sums.end(), by_key);
  auto head = [&](std::size_t d) {
    const std::vector<PairSum>& sums = domain_run_[d].pair_sums;
    return next[d] < sums.size() ? &sums[next[d]] : nullptr;
  };
  for (;;) {
    std::size_t first = domains;
    for (std::size_t d = 0; d < domains; ++d)
      if (head(d) && (first == domains || by_key(*head(d), *head(first)))) first = d;
    if (first == domains) break;
    const PairSum& p = *head(first);
    ++next[first];
    ++tally_.pair;
    tally_.virial += p.virial;
    tally_.loss_pair += p.loss;
  }
  for (DomainRun& run : domain_run_) run.pair_sums.clear();
}

void Engine::advance_by_regions(double time, bool one_epoch) {
  for (;;) {
    const std::uint64_t epoch_before = epoch();
    if (!run_window(time)) return;
    if (epoch() != epoch_before) {
      if (one_epoch) return;
      time -= last_shift_;
    }
  }
}

// Lanes that spent most of a window waiting took turns on cores busy with other work (or
// outnumber the cores): each near event then waits for a time slice of the scheduler, and a run
// of 10^5 disks beside other work went 16 times slower than on one thread. The next windows run
// on one thread, after each try that waits again twice as many (64, 128, ...). The trajectory and the sums are the same
// on any number of threads, so this changes only the speed.
void Engine::back_off_if_waiting(const std::vector<Lane>& lanes, double seconds) {
  constexpr double kMostlyWaiting = 0.5;  // two threads at work wait 6-29% of their time
  constexpr int kFirstBackoff = 64;
  double idle = 0;
  for (const Lane& lane : lanes) idle += lane.stats.idle_seconds;
  if (!(idle > kMostlyWaiting * seconds * static_cast<double>(lanes.size()))) {
    lanes_backoff_ = 0;
    return;
  }
  lanes_backoff_ = lanes_backoff_ == 0 ? kFirstBackoff : std::min(2 * lanes_backoff_, 1 << 20);
  lanes_off_ = lanes_backoff_;
  ++domain_stats_.backoffs;
}

// One window: every domain's events before the earlier of `time` and the schedule's limit,
// then the schedule's rebase or renumbering if due. False once the next event is past `time`.
bool Engine::run_window(double time) {
  const int wanted = std::max(1, std::min(tuning_.domain_threads, domain_map_.domains()));
  const int threads = lanes_off_ > 0 ? 1 : wanted;
  lanes_off_ = std::max(0, lanes_off_ - 1);
  const double target = std::nextafter(time, kNever);  // every key with time <= `time`
  const double limit = std::min(target, schedule_limit());
  ++domain_stats_.windows;
  for (DomainRun& run : domain_run_) run.private_clock = now_;
  std::vector<Lane> lanes(static_cast<std::size_t>(threads));
  for (Lane& lane : lanes) lane.near_clock = now_;
  // Every head published afresh: since the last window the calendars moved (renewals, a
  // rebase's shift), and a published head must never lie after its domain's first event.
  for (int d = 0; d < domain_map_.domains(); ++d) publish(d);
  posting_ = threads > 1;
  if (posting_) grid_.set_concurrent(true);
  in_lanes_ = true;
  abort_ = false;
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
  auto share = [&](int k) {
    try {
      run_domains(k, threads, limit, lanes[static_cast<std::size_t>(k)]);
    } catch (...) {
      failures[static_cast<std::size_t>(k)] = std::current_exception();
      abort_ = true;
    }
  };
  const auto started = std::chrono::steady_clock::now();
  if (threads == 1) {
    share(0);
  } else {
    if (!lane_pool_ || lane_pool_->lanes() != threads) lane_pool_ = std::make_unique<LanePool>(threads);
    lane_pool_->run(share);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  domain_stats_.window_seconds += seconds;
  t_current_domain = -1;
  for (int d = 0; d < domain_map_.domains(); ++d) publish(d);  // the posts at or after the limit taken in
  posting_ = in_lanes_ = false;
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  if (threads > 1) back_off_if_waiting(lanes, seconds);
  for (const Lane& lane : lanes) {
    add_counts(counters_, lane.counters);
    add_stats(domain_stats_, lane.stats);
    now_ = std::max(now_, lane.near_clock);
    if (measuring_) {
      tally_.events += lane.counters.events;
      tally_.tc_elastic += lane.counters.tc_elastic;
    }
  }
  for (const DomainRun& run : domain_run_) now_ = std::max(now_, run.private_clock);
  trim_logs(Key{kNever, std::numeric_limits<int>::max()}, 0, 1);
  commit_pair_sums();
  // As the sequential loop: out-of-date tops renewed up to the next event, the schedule's
  // rebase and renumbering before it if it is due and not past the target.
  const Key head = global_head();
  if (!(head.time <= time)) return false;
  keep_time_schedule();
  return true;
}

}  // namespace vp

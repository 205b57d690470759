// The engine's construction and reads, its events and the clock. Predictions are in
// engine_predict.cpp, the start and the cell grid's layout in engine_layout.cpp, the checks
// (validate) in engine_validate.cpp.
#include "core/engine/engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/engine/collide.hpp"
#include "core/engine/contact.hpp"
#include "core/engine/format.hpp"
#include "core/engine/periodic.hpp"

namespace vp {

namespace {

// Zero-time events in a row beyond this mean a deadlock (e.g. inelastic collapse): stop with
// context rather than spin.
constexpr std::uint64_t kMaxEventsAtOneTime = 1000000;
constexpr double kClockTolerance = 1e-11;  // position error from the clock's digits, in diameters
// Rows that follow the density are cut again every this many rebases (the profile drifts
// slowly; a cut costs a prediction of every body).
constexpr std::uint64_t kRebasesPerGrid = 4;
// Inelastic collapse watchdog: a disk whose successive disk-disk collisions come within
// kRapidGap d / |s . v_ij| of each other this many times in a row is in a collapsing cluster
// (the gaps shrink geometrically). A gas, even a dense elastic one, never does this.
constexpr double kRapidGap = 1e-6;
constexpr std::uint32_t kMaxRapidCollisions = 20000;
// Events without a single disk-disk collision beyond this (plus a per-disk allowance) mean a
// gas too dilute to ever reach a duration counted in collisions per particle.
constexpr std::uint64_t kMaxEventsWithoutCollision = 20000000;
// Memory order: systems of this many disks or more are renumbered into their cells' curve
// order (smaller ones fit the cache in any order), every kEventsPerRenumbering events per disk
// (a few collisions per particle, as often as the clock's rebase: a renumbering costs about as
// much as 10^4 events in a box of 10^4 disks, 8% of the events' time when done every 2 events
// per disk, docs/PERFORMANCE.md).
constexpr int kRenumberFrom = 32768;
constexpr std::uint64_t kEventsPerRenumbering = 16;

}  // namespace

Engine::Engine(const SceneParams& scene, std::uint64_t stream, EngineTuning tuning) : Engine(scene, tuning, stream) {
  place_random(rng_);
  init_common();
}

Engine::Engine(const SceneParams& scene, const std::vector<DiskState>& disks, PistonState piston, std::uint64_t stream,
               EngineTuning tuning)
    : Engine(scene, tuning, stream) {
  if (static_cast<int>(disks.size()) != scene_.n)
    throw EngineError("given start has " + std::to_string(disks.size()) +
                      " disks, scene says n = " + std::to_string(scene_.n));
  disk_.clear();
  for (const DiskState& d : disks) disk_.push_back(DiskRecord{{d.x, d.z, d.vx, d.vz, 0}, 0, 0, 0});
  piston_ = piston;
  piston_.t = 0;
  init_common();
}

Engine::Engine(const SceneParams& scene, EngineTuning tuning, std::uint64_t stream)
    : scene_((validate_scene(scene), scene)),
      tuning_(tuning),
      g_(scene.effective_gravity()),
      radius_(0.5 * scene.diameter),
      piston_mass_(scene.piston_mass()),
      rng_(scene.seed, stream),
      time_schedule_(tuning.time_schedule || tuning.domains_x * tuning.domains_z > 1),
      by_domains_(tuning.domains_x * tuning.domains_z > 1) {
  if (by_domains_ && scene_.has_piston())
    throw EngineError("domains_x x domains_z = " + std::to_string(tuning_.domains_x) + " x " +
                      std::to_string(tuning_.domains_z) +
                      ": region by region runs the periodic bulk box only (wall = periodic)");
}

void Engine::init_common() {
  const int n = scene_.n;
  for (DiskRecord& r : disk_) {
    r.count = 0;
    r.last_collision = -std::numeric_limits<double>::infinity();
    r.rapid = 0;
  }
  events_.assign(n + 1, Event{});
  best_pair_.assign(n, Event{});
  external_id_.resize(n);
  for (int i = 0; i < n; ++i) external_id_[i] = i;
  index_ids();
  renumber_every_ = tuning_.never_renumber   ? 0
                    : tuning_.renumber_every ? tuning_.renumber_every
                    : n >= kRenumberFrom     ? kEventsPerRenumbering * static_cast<std::uint64_t>(n)
                                             : 0;
  double v2 = 0;
  for (const auto& d : disk_) v2 += d.vx * d.vx + d.vz * d.vz;
  speed_scale_ = std::max(std::sqrt(v2 / n), 1e-300);
  no_collision_limit_ = kMaxEventsWithoutCollision + 20000ull * static_cast<std::uint64_t>(n);
  rebase_every_ = tuning_.rebase_every ? tuning_.rebase_every
                                       : std::max<std::uint64_t>(1u << 16, 16ull * static_cast<std::uint64_t>(n));
  build_grid();
  if (renumber_every_) renumber();
  set_rebase_horizon();
  validate();
}

// ---------------------------------------------------------------------------------------
// Reads

double Engine::total_energy() const {
  double e = 0;
  for (int i = 0; i < scene_.n; ++i) {
    double x, z, vx, vz;
    motion_at(i, now_, x, z, vx, vz);
    e += 0.5 * scene_.mass * (vx * vx + vz * vz) + scene_.mass * g_ * z;
  }
  if (scene_.has_piston()) {
    const double v = piston_velocity_at(now_);
    e += 0.5 * piston_mass_ * v * v + piston_mass_ * g_ * piston_height_at(now_);
  }
  return e;
}

std::uint64_t Engine::state_hash() const {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the raw state
  auto mix = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= b[k];
      h *= 1099511628211ULL;
    }
  };
  for (int id = 0; id < scene_.n; ++id) mix(&disk_state(id), sizeof(DiskState));
  mix(&piston_, sizeof piston_);
  mix(&now_, sizeof now_);
  mix(&counters_.pair, sizeof counters_.pair);
  mix(&counters_.events, sizeof counters_.events);
  return h;
}

Engine::DiskArrays Engine::disk_arrays() const {
  DiskArrays out;
  for (const DiskRecord& r : disk_) {
    out.states.push_back(r);
    out.counts.push_back(r.count);
    out.last_collisions.push_back(r.last_collision);
    out.rapids.push_back(r.rapid);
  }
  return out;
}

void Engine::set_disk_records(const DiskArrays& arrays) {
  const std::size_t n = arrays.states.size();
  disk_.clear();
  if (arrays.counts.size() != n || arrays.last_collisions.size() != n || arrays.rapids.size() != n) return;
  for (std::size_t i = 0; i < n; ++i)
    disk_.push_back(DiskRecord{arrays.states[i], arrays.counts[i], arrays.last_collisions[i], arrays.rapids[i]});
}

std::size_t Engine::memory_bytes() const {
  std::size_t bytes = disk_.capacity() * sizeof(DiskRecord) + events_.capacity() * sizeof(Event) +
                      best_pair_.capacity() * sizeof(Event) +
                      (external_id_.capacity() + internal_index_.capacity() + cell_curve_.capacity()) * sizeof(int);
  bytes += grid_.memory_bytes() + queue_.memory_bytes();
  for (const DomainCalendar& q : domain_queues_) bytes += q.memory_bytes();
  bytes += domain_slot_of_.capacity() * sizeof(std::int32_t);
  return bytes;
}

// ---------------------------------------------------------------------------------------
// Events

void Engine::sync(int i) {
  const DiskState& s = disk_[i];
  grid_.set_state(i, s.x, s.z, s.vx, s.vz, s.t);
}

void Engine::sync_all() {
  for (int i = 0; i < scene_.n; ++i) sync(i);
}

void Engine::advance_disk(int i, double time) {
  DiskState& s = disk_[i];
  const double dt = time - s.t;
  s.x += s.vx * dt;
  if (grid_.shape().nx == 1) {  // no wrap events: keep digits
    // floor(q) without a call into libm (baseline x86-64 has no rounding instruction) and
    // without a branch on whether the disk wrapped (a coin toss in a narrow box): truncate,
    // then step down below zero. Exact for |q| < 2^52, which a flight between events never nears.
    const double q = s.x / scene_.width;
    double whole;
    if (std::fabs(q) < 4503599627370496.0) {
      long long truncated = static_cast<long long>(q);
      truncated -= static_cast<double>(truncated) > q;  // an integer subtract of a flag: no branch
      whole = static_cast<double>(truncated);
    } else {
      whole = std::floor(q);
    }
    s.x -= scene_.width * whole;
  }
  s.z += s.vz * dt - 0.5 * g_ * dt * dt;
  s.vz -= g_ * dt;
  s.t = time;
}

void Engine::advance_piston(double time) {
  const double dt = time - piston_.t;
  piston_.z += piston_.v * dt - 0.5 * g_ * dt * dt;
  piston_.v -= g_ * dt;
  piston_.t = time;
}

void Engine::flush() {
  if (!measuring_) return;
  const double duration = now_ - integrated_until_;
  if (duration > 0) {
    const double t0 = integrated_until_;
    add_piston_flight(tally_, dwell_, piston_height_at(t0), piston_velocity_at(t0), g_, duration, z_ref_);
  }
  integrated_until_ = now_;
}

void Engine::start_measuring(double z_ref, DwellHistogram* dwell) {
  measuring_ = true;
  z_ref_ = z_ref;
  dwell_ = dwell;
  integrated_until_ = now_;
}

void Engine::stop_measuring() {
  flush();
  measuring_ = false;
  dwell_ = nullptr;
}

bool Engine::is_stale(int slot) const {
  if (slot == scene_.n) return false;
  const Event& e = events_[slot];
  if (e.kind == EventKind::disk_disk) return disk_[e.partner].count != e.partner_count;
  if (e.kind == EventKind::disk_piston) return piston_count_ != e.partner_count;
  return false;
}

// Predicts again every out-of-date event at the top of the queue, so that the top is the
// next event that really happens. Moves no body and not the clock: readers may sample any
// time up to next_event_time() afterwards.
void Engine::settle() {
  if (time_schedule_) {
    settle_on_schedule();
    return;
  }
  while (queue_.top_time() < kNever && is_stale(queue_.top())) {
    ++counters_.stale;
    predict(queue_.top());
  }
}

void Engine::settle_on_schedule() {
  if (by_domains_) {
    global_head();  // (it renews the out-of-date heads in the global order)
    return;
  }
  while (queue_.top_time() < kNever && is_stale(queue_.top())) {
    ++counters_.stale;
    renew_stale(queue_.top(), queue_.top_time());
  }
}

// The time schedule: a prediction found out of date is made again from its own time, not from
// the last event's (which, region by region, is another domain's business): the same
// prediction whichever region's events came before it.
void Engine::renew_stale(int slot, double time) {
  predict(slot, time);
}

double Engine::next_event_time() {
  settle();
  return by_domains_ ? global_head().time : queue_.top_time();
}

// Watchdog: the clock never runs back, and zero-time events in a row stay few (more mean a
// deadlock, e.g. an inelastic collapse). The watchdogs and the switch are inlined into step();
// their failures (building a message) are out of line, off the event loop's path.
[[gnu::always_inline]] inline void Engine::watch_clock(int slot, double t) {
  if (t > now_) {
    events_at_same_time_ = 0;
    return;
  }
  if (t < now_ || ++events_at_same_time_ > kMaxEventsAtOneTime) clock_failure(slot, t);
}

void Engine::clock_failure(int slot, double t, double clock) const {
  if (t < clock)
    throw EngineError("event of body " + std::to_string(slot) + " at t = " + format_number(t) +
                      " before now = " + format_number(clock));
  throw EngineError("deadlock: more than " + std::to_string(kMaxEventsAtOneTime) +
                    " events at t = " + format_number(now_) + ", last at " + describe(std::min(slot, scene_.n - 1)) +
                    " (inelastic collapse? try the TC model, key tc)");
}

// Watchdog: a gas too dilute to collide never reaches a duration counted in collisions.
[[gnu::always_inline]] inline void Engine::watch_dilution() {
  if (++events_without_collision_ > no_collision_limit_) dilution_failure();
}

void Engine::dilution_failure() const {
  throw EngineError("no disk-disk collision in " + std::to_string(events_without_collision_) +
                    " events (t = " + format_number(time_offset_ + now_) +
                    "): the gas is too dilute to collide, and durations count disk-disk collisions; "
                    "lower v_wall or raise n / width");
}

// The rebase rule: every rebase_every_ events, and sooner once the clock has passed the
// horizon where positions lose precision (set_rebase_horizon), after at least N events.
[[gnu::always_inline]] inline bool Engine::rebase_due() {
  ++events_since_rebase_;
  return (events_since_rebase_ >= rebase_every_ ||
          (now_ > rebase_horizon_ && events_since_rebase_ >= static_cast<std::uint64_t>(scene_.n))) &&
         !tuning_.never_rebase;
}

// The one switch over the event kinds.
[[gnu::always_inline]] inline void Engine::handle(int slot, const Event& e, Counters& count) {
  switch (e.kind) {
    case EventKind::disk_disk:
      do_pair(slot, e.partner, e.time, count);
      break;
    case EventKind::disk_wall:
      do_wall(slot);
      break;
    case EventKind::disk_piston:
      do_piston(slot);
      break;
    case EventKind::cell_crossing:
      do_crossing(slot, e.side, e.time, count);
      break;
    case EventKind::piston_row:
      do_piston_row(e.side);
      break;  // the piston's slot, N
    case EventKind::none:
      throw EngineError("a slot without an event popped at a finite time, body " + std::to_string(slot) +
                        " at t = " + format_number(now_));
  }
}

// One event, whichever the order (step's and, region by region, each domain's).
[[gnu::always_inline]] inline void Engine::process(int slot, double t) {
  now_ = t;
  const Event e = events_[slot];
  const std::uint64_t pairs = counters_.pair;
  handle(slot, e, counters_);
  if (counters_.pair != pairs) events_without_collision_ = 0;
  watch_dilution();
  last_event_ = e;
  last_event_body_ = slot;
  ++counters_.events;
  if (measuring_) ++tally_.events;
}

// Region by region (engine_domains.cpp): the event, its counts into a thread's own.
void Engine::process_in_lane(int slot, Counters& count) {
  const Event e = events_[slot];
  handle(slot, e, count);
  ++count.events;
}

bool Engine::step() {
  if (time_schedule_) return step_on_schedule();
  settle();
  const int slot = queue_.top();
  const double t = queue_.top_time();
  if (!(t < kNever)) return false;
  watch_clock(slot, t);
  process(slot, t);
  if (rebase_due()) rebase();
  if (renumber_due()) renumber();
  return true;
}

// step() under the time schedule (and by domains: the global order over their calendars).
bool Engine::step_on_schedule() {
  settle();
  keep_time_schedule();
  const Key head = by_domains_ ? global_head() : Key{queue_.top_time(), queue_.top()};
  if (!(head.time < kNever)) return false;
  watch_clock(head.slot, head.time);
  process(head.slot, head.time);
  return true;
}

// The TC model: a collision within tc of either disk's previous one is elastic.
[[gnu::always_inline]] inline double Engine::pair_restitution(int i, int j, double now, Counters& count) {
  if (scene_.tc > 0 && scene_.alpha < 1 &&
      (now - disk_[i].last_collision < scene_.tc || now - disk_[j].last_collision < scene_.tc)) {
    ++count.tc_elastic;
    if (measuring_ && !in_lanes_) ++tally_.tc_elastic;  // (in a window's lanes: from their counts at its end)
    return 1;
  }
  return scene_.alpha;
}

// Watchdog of inelastic collapse: each disk's run of collisions within kRapidGap d / |s . v_ij|
// of its previous one (`approach`: the pair's approach speed).
[[gnu::always_inline]] inline void Engine::watch_collapse(int i, int j, double approach, double now) {
  const double rapid_gap = kRapidGap * scene_.diameter / std::max(approach, speed_scale_);
  for (int k : {i, j}) {
    disk_[k].rapid = (now - disk_[k].last_collision < rapid_gap) ? disk_[k].rapid + 1 : 0;
    if (disk_[k].rapid > kMaxRapidCollisions) collapse_failure(k, k == i ? j : i, rapid_gap);
  }
}

void Engine::collapse_failure(int k, int partner, double rapid_gap) const {
  throw EngineError("inelastic collapse: " + describe(k) + " had " + std::to_string(disk_[k].rapid) +
                    " disk-disk collisions in a row within " + format_number(rapid_gap) +
                    " of each other, the last with disk " + std::to_string(partner) +
                    ", at t = " + format_number(time_offset_ + now_) +
                    "; enable the TC model (key tc, e.g. tc = 1e-4 of a mean free time) or raise v_wall");
}

// The prefetches (hints only) ask for what the two predictions will touch while the
// collision is computed: in a large box each is a cache miss that would otherwise wait its
// turn (10^6 disks: +5% collisions/s, docs/PERFORMANCE.md).
inline void Engine::add_pair_sums(int i, double now, double virial, double loss) {
  if (in_lanes_) {
    domain_run_[static_cast<std::size_t>(domain_map_.domain_of(grid_.cell_of(i)))].pair_sums.push_back(
        {{now, i}, virial, loss});
    return;
  }
  ++tally_.pair;
  tally_.virial += virial;
  tally_.loss_pair += loss;
}

void Engine::do_pair(int i, int j, double now, Counters& count) {
  for (int k : {i, j}) {
    grid_.prefetch_disk(k);
    prefetch_slot(k);
    __builtin_prefetch(&best_pair_[k]);
  }
  advance_disk(i, now);
  advance_disk(j, now);
  DiskState& a = disk_[i];
  DiskState& b = disk_[j];
  const double dx = nearest_image(a.x - b.x, scene_.width);
  const double dz = grid_.shape().periodic_z ? nearest_image(a.z - b.z, scene_.height) : a.z - b.z;
  const double dist = std::sqrt(dx * dx + dz * dz);
  const double sx = dx / dist, sz = dz / dist;
  if (sx * (a.vx - b.vx) + sz * (a.vz - b.vz) < 0) {
    const double alpha = pair_restitution(i, j, now, count);
    watch_collapse(i, j, std::fabs(sx * (a.vx - b.vx) + sz * (a.vz - b.vz)), now);
    const PairCollision pc = collide_disks(a.vx, a.vz, b.vx, b.vz, sx, sz, alpha, scene_.mass);
    ++count.pair;
    if (measuring_) add_pair_sums(i, now, scene_.diameter * pc.impulse, pc.energy_loss);
    disk_[i].last_collision = disk_[j].last_collision = now;
    ++disk_[i].count;
    ++disk_[j].count;
  }
  sync(i);
  sync(j);
  grid_.prefetch_neighbourhood(grid_.cell_of(j));
  predict(i, now);
  predict(j, now);
}

void Engine::do_wall(int i) {
  advance_disk(i, now_);
  DiskState& s = disk_[i];
  if (s.vz <= 0) {  // approaching, or resting on the wall (which would sink into it at once)
    s.z = radius_;  // on the wall exactly: keeps round-off from accumulating below it
    double momentum, energy;
    if (scene_.wall == WallKind::sawtooth) {
      momentum = bounce_sawtooth(s.vz, scene_.v_wall, scene_.mass);
      energy = scene_.v_wall * momentum;
    } else {
      const double before = 0.5 * scene_.mass * (s.vx * s.vx + s.vz * s.vz);
      const double sd = std::sqrt(scene_.wall_temperature / scene_.mass);
      const double vz_in = s.vz;
      s.vx = sd * rng_.normal();
      s.vz = sd * rng_.wall_normal_speed();
      momentum = scene_.mass * (s.vz - vz_in);
      energy = 0.5 * scene_.mass * (s.vx * s.vx + s.vz * s.vz) - before;
    }
    ++counters_.wall;
    ++disk_[i].count;
    if (measuring_) {
      ++tally_.wall;
      tally_.wall_momentum += momentum;
      tally_.wall_energy += energy;
    }
  }
  sync(i);
  predict(i);
}

void Engine::do_piston(int i) {
  flush();
  advance_disk(i, now_);
  advance_piston(now_);
  DiskState& s = disk_[i];
  if (s.vz > piston_.v) {
    const PistonCollision pc = collide_piston(s.vz, piston_.v, scene_.mass, piston_mass_, scene_.alpha_p);
    ++counters_.piston;
    ++disk_[i].count;
    ++piston_count_;
    if (measuring_) {
      ++tally_.piston;
      tally_.loss_piston += pc.energy_loss;
    }
  }
  sync(i);
  predict(i);
  predict_piston_row();
  // The other disks' piston predictions are left as they are. A collision only ever pushes
  // the piston up (the disk was approaching it, so the impulse on the piston is upward): from
  // now on it is higher at every time than on the path those predictions assumed, so no disk
  // can reach it earlier than predicted. A disk whose event is a contact with the piston pops
  // it out of date (its piston count) and is predicted again then, like a disk whose partner
  // has collided; every other disk's events come before its piston contact already, so none
  // of the rows in reach is predicted again (docs/PERFORMANCE.md: what that had cost).
}

void Engine::do_crossing(int i, int side, double now, Counters& count) {
  advance_disk(i, now);
  DiskState& s = disk_[i];
  const GridShape& gs = grid_.shape();
  const int c = grid_.cell_of(i);
  int col = grid_.column(c), row = grid_.row(c);
  switch (side) {
    case side_right:
      if (++col == gs.nx) {
        col = 0;
        s.x -= scene_.width;
      }
      break;
    case side_left:
      if (--col < 0) {
        col = gs.nx - 1;
        s.x += scene_.width;
      }
      break;
    case side_up:
      if (++row == gs.nz) {
        row = 0;
        s.z -= gs.period_z;
      }
      break;
    case side_down:
      if (--row < 0) {
        row = gs.nz - 1;
        s.z += gs.period_z;
      }
      break;
    default:
      throw EngineError("crossing with bad side for " + describe(i));
  }
  prefetch_slot(i);
  grid_.prefetch_neighbourhood(grid_.cell(col, row));
  grid_.move(i, grid_.cell(col, row));
  if (by_domains_) leave_domain(i, c);
  sync(i);
  ++count.crossings;
  predict_after_crossing(i, side, now);
}

void Engine::do_piston_row(int side) {
  flush();
  advance_piston(now_);
  const GridShape& gs = grid_.shape();
  if (side == side_up) {
    ++piston_row_;
  } else {
    --piston_row_;
    // Disks of the row that just came within reach get a piston contact.
    const int r = piston_reach_row();
    if (r >= 0)
      for (int cx = 0; cx < gs.nx; ++cx)
        for (int k : grid_.members(grid_.cell(cx, r))) refresh_piston_contact(k);
  }
  ++counters_.crossings;
  predict_piston_row();
}

// A position read at time t carries an error of about ulp(t) |v|: rebase before that reaches
// kClockTolerance (times the diameter) for the fastest body, as well as every rebase_every_
// events.
void Engine::set_rebase_horizon() {
  double v2 = piston_.v * piston_.v;
  for (const auto& d : disk_) v2 = std::max(v2, d.vx * d.vx + d.vz * d.vz);
  // Bodies speed up between rebases (falling, hit by the wall): allow a factor of 4, plus a
  // fall through the whole column.
  const double v = 4 * std::sqrt(v2) + std::sqrt(2 * g_ * std::max(piston_.z, scene_.diameter)) + 1e-300;
  rebase_horizon_ = kClockTolerance * scene_.diameter / (v * std::numeric_limits<double>::epsilon());
  if (time_schedule_ && tuning_.rebase_interval > 0)
    rebase_horizon_ = std::min(rebase_horizon_, tuning_.rebase_interval);
}

void Engine::rebase() {
  flush();
  const double shift = now_;
  for (int i = 0; i < scene_.n; ++i) {
    advance_disk(i, now_);
    disk_[i].t = 0;
    disk_[i].last_collision -= shift;
    sync(i);
  }
  if (scene_.has_piston()) advance_piston(now_);
  piston_.t = 0;
  now_ = 0;
  integrated_until_ = 0;
  time_offset_ += shift;
  last_shift_ = shift;
  events_since_rebase_ = 0;
  ++counters_.rebases;
  set_rebase_horizon();
  // The grid follows the piston: rebuild when the piston has left the rows' comfortable range,
  // and every kRebasesPerGrid rebases where the rows follow the density.
  const double z = piston_.z;
  if (scene_.has_piston() && (z > 1.5 * grid_built_z_ || z < grid_built_z_ / 1.5 ||
                              (!grid_.shape().row_lo.empty() && counters_.rebases % kRebasesPerGrid == 0))) {
    build_grid();
    return;
  }
  // Otherwise every prediction still holds (the bodies only moved on to the new origin, the
  // cells are the same): the times move with the clock. The subtraction is exact for every
  // event before 2 * shift (Sterbenz), and it spares a prediction of every body.
  for (Event& e : events_) e.time -= shift;
  for (Event& e : best_pair_) e.time -= shift;
  if (!by_domains_) queue_.shift(shift);
  for (DomainCalendar& q : domain_queues_) q.shift(shift);
  renumber_at_ -= shift;
}

[[gnu::always_inline]] inline bool Engine::renumber_due() {
  return renumber_every_ && ++events_since_renumber_ >= renumber_every_;
}

// The time schedule: the rebase once the first event that really happens is at or past the
// horizon, the renumbering once it is at or past renumber_at_ (each before that event).
// Region by region the same: every domain stops before the earlier of the two (schedule_limit).
double Engine::schedule_limit() const {
  return std::min(tuning_.never_rebase ? kNever : rebase_horizon_, renumber_every_ ? renumber_at_ : kNever);
}

void Engine::keep_time_schedule() {
  auto next_time = [this] { return by_domains_ ? global_head().time : queue_.top_time(); };
  double next = next_time();
  if (!(next < kNever)) return;
  if (!tuning_.never_rebase && next >= rebase_horizon_) {
    rebase();
    next = next_time();  // (in the new epoch)
  }
  if (renumber_every_ && next >= renumber_at_) renumber();
}

// Every kEventsPerRenumbering events per disk, as the count rule, but at a time: the interval
// the last one took scaled to that many events (the first from a crossing time per disk).
void Engine::set_renumber_time(std::uint64_t events_in_interval) {
  if (!renumber_every_) return;
  if (events_in_interval == 0 || renumber_interval_ <= 0) {
    double v2 = 0;
    for (const auto& d : disk_) v2 += d.vx * d.vx + d.vz * d.vz;
    const double speed = std::sqrt(v2 / scene_.n) + 1e-300;
    renumber_interval_ = static_cast<double>(kEventsPerRenumbering) * grid_.shape().cell_width / speed;
  } else {
    const double scale = static_cast<double>(renumber_every_) / static_cast<double>(events_in_interval);
    renumber_interval_ *= std::clamp(scale, 0.25, 4.0);
  }
  renumber_at_ = now_ + renumber_interval_;
  events_at_renumber_ = counters_.events;
}

// ---------------------------------------------------------------------------------------
// Stepping helpers

void Engine::advance_events(std::uint64_t count) {
  for (std::uint64_t k = 0; k < count; ++k)
    if (!step()) return;
}

void Engine::advance_to(double time) {
  if (by_domains_) {
    advance_by_regions(time, false);
    return;
  }
  while (next_event_time() <= time) {
    const std::uint64_t before = epoch();
    if (!step()) return;
    if (epoch() != before) time -= last_shift_;  // the target is in the old epoch's clock
  }
}

void Engine::advance_window(double time) {
  if (by_domains_) {
    advance_by_regions(time, true);
    return;
  }
  const std::uint64_t before = epoch();
  while (epoch() == before && next_event_time() <= time)
    if (!step()) return;
}

void Engine::advance_collisions_per_particle(double target) {
  const double pairs = std::ceil(target * scene_.n / 2);
  while (static_cast<double>(counters_.pair) < pairs)
    if (!step()) return;
}

}  // namespace vp

// The engine's construction, reads and checks, its events and the clock. Predictions are in
// engine_predict.cpp, the start and the cell grid's layout in engine_layout.cpp.
#include "core/engine/engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/engine/collide.hpp"
#include "core/engine/contact.hpp"
#include "core/engine/format.hpp"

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

// Beyond 1e-9 d, validate() allows the coordinates' own round-off: a position of size z holds
// only ~ulp(z) (6.8e7 d up, in a sawtooth-heated elastic gas, that is 1.5e-8 d).
double position_roundoff(double size) {
  return 8 * std::numeric_limits<double>::epsilon() * size;
}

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
  disk_ = disks;
  for (auto& d : disk_) d.t = 0;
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
      rng_(scene.seed, stream) {}

void Engine::init_common() {
  const int n = scene_.n;
  count_.assign(n, 0);
  last_collision_.assign(n, -std::numeric_limits<double>::infinity());
  events_.assign(n + 1, Event{});
  best_pair_.assign(n, Event{});
  rapid_.assign(n, 0);
  double v2 = 0;
  for (const auto& d : disk_) v2 += d.vx * d.vx + d.vz * d.vz;
  speed_scale_ = std::max(std::sqrt(v2 / n), 1e-300);
  no_collision_limit_ = kMaxEventsWithoutCollision + 20000ull * static_cast<std::uint64_t>(n);
  rebase_every_ = tuning_.rebase_every ? tuning_.rebase_every
                                       : std::max<std::uint64_t>(1u << 16, 16ull * static_cast<std::uint64_t>(n));
  build_grid();
  set_rebase_horizon();
  validate();
}

// ---------------------------------------------------------------------------------------
// Reads

double Engine::total_energy() const {
  double e = 0;
  for (int i = 0; i < scene_.n; ++i) {
    double x, z, vx, vz;
    disk_at(i, now_, x, z, vx, vz);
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
  for (const auto& s : disk_) mix(&s, sizeof s);
  mix(&piston_, sizeof piston_);
  mix(&now_, sizeof now_);
  mix(&counters_.pair, sizeof counters_.pair);
  mix(&counters_.events, sizeof counters_.events);
  return h;
}

std::size_t Engine::memory_bytes() const {
  std::size_t bytes = disk_.capacity() * sizeof(DiskState) + count_.capacity() * sizeof(std::uint64_t) +
                      last_collision_.capacity() * sizeof(double) + rapid_.capacity() * sizeof(std::uint32_t) +
                      events_.capacity() * sizeof(Event) + best_pair_.capacity() * sizeof(Event);
  bytes += grid_.memory_bytes() + queue_.memory_bytes();
  return bytes;
}

std::string Engine::describe(int i) const {
  double x, z, vx, vz;
  disk_at(i, now_, x, z, vx, vz);
  return "disk " + std::to_string(i) + " at (" + format_number(x) + ", " + format_number(z) + ") v (" +
         format_number(vx) + ", " + format_number(vz) + ") cell " + std::to_string(grid_.cell_of(i));
}

void Engine::validate() const {
  const double d = scene_.diameter;
  const double tol = 1e-9 * d;
  const GridShape& gs = grid_.shape();
  const double zp = scene_.has_piston() ? piston_height_at(now_) : 0;
  const std::string when = " at t = " + format_number(now_) + " after " + std::to_string(counters_.events) + " events";
  std::vector<double> xs(scene_.n), zs(scene_.n);
  for (int i = 0; i < scene_.n; ++i) {
    double vx, vz;
    disk_at(i, now_, xs[i], zs[i], vx, vz);
    if (!std::isfinite(xs[i]) || !std::isfinite(zs[i]) || !std::isfinite(vx) || !std::isfinite(vz))
      throw EngineError("validate: non-finite state of " + describe(i) + when);
    if (scene_.has_piston()) {
      if (zs[i] < radius_ - tol) throw EngineError("validate: " + describe(i) + " is below the wall" + when);
      if (zs[i] > zp - radius_ + tol + position_roundoff(std::max(std::fabs(zs[i]), std::fabs(zp))))
        throw EngineError("validate: " + describe(i) + " is above the piston face Z = " + format_number(zp) + when);
    }
    // The disk must be in (or on the boundary of) the cell it is registered in, and its cell's
    // mirror of its state (for the vectorised filters) must be exact.
    const int c = grid_.cell_of(i);
    if (grid_.mirrored()) {
      const PartnerStates m = grid_.states(c);
      const int k = grid_.slot_of(i);
      const DiskState& st = disk_[i];
      if (m.x[k] != st.x || m.z[k] != st.z || m.vx[k] != st.vx || m.vz[k] != st.vz || m.t[k] != st.t)
        throw EngineError("validate: the cell's copy of the state of " + describe(i) + " is out of date" + when);
    }
    const int col = grid_.column(c), row = grid_.row(c);
    const double slack = 1e-7 * std::max(gs.cell_width, gs.row_height) + 1e-9 * scene_.width;
    if ((gs.nx > 1 && (xs[i] < grid_.x_lo(col) - slack || xs[i] > grid_.x_hi(col) + slack)) ||
        (row > 0 && zs[i] < grid_.z_lo(row) - slack) ||
        (std::isfinite(grid_.z_hi(row)) && zs[i] > grid_.z_hi(row) + slack))
      throw EngineError("validate: " + describe(i) + " is outside its cell" + when);
  }
  // Overlaps, from the positions copied in cell order (each cell's members side by side): the
  // neighbouring cells are then read from contiguous memory, where in index order each partner
  // had been a cache miss in a large system.
  CellOrdered cells;
  cells.start.reserve(static_cast<std::size_t>(grid_.cells()) + 1);
  for (int c = 0; c < grid_.cells(); ++c) {
    cells.start.push_back(static_cast<int>(cells.id.size()));
    for (int i : grid_.members(c)) {
      cells.id.push_back(i);
      cells.x.push_back(xs[i]);
      cells.z.push_back(zs[i]);
    }
  }
  cells.start.push_back(static_cast<int>(cells.id.size()));
  for (int c = 0; c < grid_.cells(); ++c) check_overlaps(c, cells, when);
  if (!queue_.check()) throw EngineError("validate: event queue out of order" + when);
}

// Overlaps of the disks of cell c with the disks of higher index in its neighbourhood, beyond
// 1e-9 d and the coordinates' own round-off.
void Engine::check_overlaps(int c, const CellOrdered& cells, const std::string& when) const {
  const double d = scene_.diameter;
  const double tol = 1e-9 * d;
  const double w = scene_.width;
  const GridShape& gs = grid_.shape();
  if (cells.start[c] == cells.start[c + 1]) return;
  // The neighbourhood, each cell once (with fewer than 3 columns or rows they repeat).
  const int col = grid_.column(c), row = grid_.row(c);
  int neighbours[9], count = 0;
  for (int oz = -1; oz <= 1; ++oz) {
    int r = row + oz;
    if (gs.periodic_z) r = r < 0 ? r + gs.nz : (r >= gs.nz ? r - gs.nz : r);
    if (r < 0 || r >= gs.nz) continue;
    for (int ox = -1; ox <= 1; ++ox) {
      const int k = col + ox, other = grid_.cell(k < 0 ? k + gs.nx : (k >= gs.nx ? k - gs.nx : k), r);
      if (std::find(neighbours, neighbours + count, other) == neighbours + count) neighbours[count++] = other;
    }
  }
  for (int a = cells.start[c]; a < cells.start[c + 1]; ++a) {
    const int i = cells.id[a];
    const double xi = cells.x[a], zi = cells.z[a];
    for (int n = 0; n < count; ++n) {
      for (int b = cells.start[neighbours[n]]; b < cells.start[neighbours[n] + 1]; ++b) {
        const int j = cells.id[b];
        if (j <= i) continue;
        double dx = cells.x[b] - xi, dz = cells.z[b] - zi;
        // the nearest image (std::round only where it is not this one: the same values)
        if (std::fabs(dx) >= 0.5 * w) dx -= w * std::round(dx / w);
        if (gs.periodic_z && std::fabs(dz) >= 0.5 * gs.period_z) dz -= gs.period_z * std::round(dz / gs.period_z);
        if (dx * dx + dz * dz >= d * d) continue;  // a diameter apart: no overlap whatever the allowance
        const double limit =
            std::max(0.0, d - tol - position_roundoff(std::max({std::fabs(zi), std::fabs(cells.z[b]), w})));
        if (dx * dx + dz * dz < limit * limit)
          throw EngineError("validate: overlap of " + describe(i) + " and " + describe(j) + ", distance " +
                            format_number(std::sqrt(dx * dx + dz * dz)) + when);
      }
    }
  }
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
  if (e.kind == EventKind::disk_disk) return count_[e.partner] != e.partner_count;
  if (e.kind == EventKind::disk_piston) return piston_count_ != e.partner_count;
  return false;
}

// Predicts again every out-of-date event at the top of the queue, so that the top is the
// next event that really happens. Moves no body and not the clock: readers may sample any
// time up to next_event_time() afterwards.
void Engine::settle() {
  while (queue_.top_time() < kNever && is_stale(queue_.top())) {
    ++counters_.stale;
    predict(queue_.top());
  }
}

double Engine::next_event_time() {
  settle();
  return queue_.top_time();
}

bool Engine::step() {
  settle();
  const int slot = queue_.top();
  const double t = queue_.top_time();
  if (!(t < kNever)) return false;
  if (t < now_)
    throw EngineError("event of body " + std::to_string(slot) + " at t = " + format_number(t) +
                      " before now = " + format_number(now_));
  if (t == now_) {
    if (++events_at_same_time_ > kMaxEventsAtOneTime)
      throw EngineError("deadlock: more than " + std::to_string(kMaxEventsAtOneTime) +
                        " events at t = " + format_number(now_) + ", last at " +
                        describe(std::min(slot, scene_.n - 1)) + " (inelastic collapse? try the TC model, key tc)");
  } else {
    events_at_same_time_ = 0;
  }
  now_ = t;
  const Event e = events_[slot];
  switch (e.kind) {
    case EventKind::disk_disk:
      do_pair(slot, e.partner);
      break;
    case EventKind::disk_wall:
      do_wall(slot);
      break;
    case EventKind::disk_piston:
      do_piston(slot);
      break;
    case EventKind::cell_crossing:
      do_crossing(slot, e.side);
      break;
    case EventKind::piston_row:
      do_piston_row(e.side);
      break;  // the piston's slot, N
    case EventKind::none:
      throw EngineError("a slot without an event popped at a finite time, body " + std::to_string(slot) +
                        " at t = " + format_number(t));
  }
  if (++events_without_collision_ > no_collision_limit_)
    throw EngineError("no disk-disk collision in " + std::to_string(events_without_collision_) +
                      " events (t = " + format_number(time_offset_ + now_) +
                      "): the gas is too dilute to collide, and durations count disk-disk collisions; "
                      "lower v_wall or raise n / width");
  last_event_ = e;
  last_event_body_ = slot;
  ++counters_.events;
  if (measuring_) ++tally_.events;
  if ((++events_since_rebase_ >= rebase_every_ ||
       (now_ > rebase_horizon_ && events_since_rebase_ >= static_cast<std::uint64_t>(scene_.n))) &&
      !tuning_.never_rebase)
    rebase();
  return true;
}

void Engine::do_pair(int i, int j) {
  advance_disk(i, now_);
  advance_disk(j, now_);
  DiskState& a = disk_[i];
  DiskState& b = disk_[j];
  double dx = a.x - b.x, dz = a.z - b.z;
  // The nearest image; std::round (a libm call) only when it is not this one, the usual case
  // (round of less than a half is a zero: the same values).
  const double qx = dx / scene_.width;
  if (std::fabs(qx) >= 0.5) dx -= scene_.width * std::round(qx);
  if (grid_.shape().periodic_z) {
    const double qz = dz / scene_.height;
    if (std::fabs(qz) >= 0.5) dz -= scene_.height * std::round(qz);
  }
  const double dist = std::sqrt(dx * dx + dz * dz);
  const double sx = dx / dist, sz = dz / dist;
  if (sx * (a.vx - b.vx) + sz * (a.vz - b.vz) < 0) {
    double alpha = scene_.alpha;
    if (scene_.tc > 0 && alpha < 1 &&
        (now_ - last_collision_[i] < scene_.tc || now_ - last_collision_[j] < scene_.tc)) {
      alpha = 1;
      ++counters_.tc_elastic;
      if (measuring_) ++tally_.tc_elastic;
    }
    const double approach = std::fabs(sx * (a.vx - b.vx) + sz * (a.vz - b.vz));
    const double rapid_gap = kRapidGap * scene_.diameter / std::max(approach, speed_scale_);
    for (int k : {i, j}) {
      rapid_[k] = (now_ - last_collision_[k] < rapid_gap) ? rapid_[k] + 1 : 0;
      if (rapid_[k] > kMaxRapidCollisions)
        throw EngineError("inelastic collapse: " + describe(k) + " had " + std::to_string(rapid_[k]) +
                          " disk-disk collisions in a row within " + format_number(rapid_gap) +
                          " of each other, the last with disk " + std::to_string(k == i ? j : i) +
                          ", at t = " + format_number(time_offset_ + now_) +
                          "; enable the TC model (key tc, e.g. tc = 1e-4 of a mean free time) or raise v_wall");
    }
    events_without_collision_ = 0;
    const PairCollision pc = collide_disks(a.vx, a.vz, b.vx, b.vz, sx, sz, alpha, scene_.mass);
    ++counters_.pair;
    if (measuring_) {
      ++tally_.pair;
      tally_.virial += scene_.diameter * pc.impulse;
      tally_.loss_pair += pc.energy_loss;
    }
    last_collision_[i] = last_collision_[j] = now_;
    ++count_[i];
    ++count_[j];
  }
  sync(i);
  sync(j);
  predict(i);
  predict(j);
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
      s.vz = sd * std::sqrt(-2.0 * std::log(rng_.uniform_open0()));
      momentum = scene_.mass * (s.vz - vz_in);
      energy = 0.5 * scene_.mass * (s.vx * s.vx + s.vz * s.vz) - before;
    }
    ++counters_.wall;
    ++count_[i];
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
    ++count_[i];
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
  // has collided; every other disk's events come before its piston contact already. (Every
  // disk of the rows in reach had been predicted again at each piston collision: at
  // N = 42000, W = 7000 d, 500 disks, 5 per disk-disk collision.)
}

void Engine::do_crossing(int i, int side) {
  advance_disk(i, now_);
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
  grid_.move(i, grid_.cell(col, row));
  sync(i);
  ++counters_.crossings;
  predict_after_crossing(i, side);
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
}

void Engine::rebase() {
  flush();
  const double shift = now_;
  for (int i = 0; i < scene_.n; ++i) {
    advance_disk(i, now_);
    disk_[i].t = 0;
    last_collision_[i] -= shift;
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
  // event before 2 * shift (Sterbenz), and it spares a prediction of every body, which cost
  // ~6% of a run at a rebase every ~7000 events of the default scene.
  for (Event& e : events_) e.time -= shift;
  for (Event& e : best_pair_) e.time -= shift;
  queue_.shift(shift);
}

// ---------------------------------------------------------------------------------------
// Stepping helpers

void Engine::advance_events(std::uint64_t count) {
  for (std::uint64_t k = 0; k < count; ++k)
    if (!step()) return;
}

void Engine::advance_to(double time) {
  while (next_event_time() <= time) {
    const std::uint64_t before = epoch();
    if (!step()) return;
    if (epoch() != before) time -= last_shift_;  // the target is in the old epoch's clock
  }
}

void Engine::advance_collisions_per_particle(double target) {
  const double pairs = std::ceil(target * scene_.n / 2);
  while (static_cast<double>(counters_.pair) < pairs)
    if (!step()) return;
}

}  // namespace vp

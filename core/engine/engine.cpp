#include "core/engine/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/engine/collide.hpp"
#include "core/engine/contact.hpp"
#include "core/engine/pair_scan.hpp"
#include "core/engine/constants.hpp"
#include "core/engine/format.hpp"

namespace vp {

namespace {

constexpr double kInitialPacking = 0.02;
constexpr double kDisksPerCell = 8.0;  // cell area in units of the mean area per disk under the piston
constexpr double kCellAspect = 0.5;    // cell width over row height under the piston // packing fraction of the random start under a piston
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

}  // namespace

Engine::Engine(const SceneParams& scene, std::uint64_t stream, EngineTuning tuning)
    : Engine(scene, tuning, stream) {
  place_random(rng_);
  init_common();
}

Engine::Engine(const SceneParams& scene, const std::vector<DiskState>& disks, PistonState piston,
               std::uint64_t stream, EngineTuning tuning)
    : Engine(scene, tuning, stream) {
  if (static_cast<int>(disks.size()) != scene_.n)
    throw EngineError("given start has " + std::to_string(disks.size()) + " disks, scene says n = " +
                      std::to_string(scene_.n));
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

void Engine::place_random(Rng& rng) {
  const int n = scene_.n;
  const double d = scene_.diameter, w = scene_.width;
  const double area = n * kPi * d * d / 4;
  double zmin = radius_, zmax;
  if (scene_.has_piston()) {
    const double column = std::max(area / (kInitialPacking * w), d);
    zmax = radius_ + column;
    piston_ = {zmax + radius_, 0.0, 0.0};
  } else {
    zmin = 0;
    zmax = scene_.height;
  }
  // Random sequential addition with a scratch grid of cells >= d for the overlap test.
  const int gx = std::max(1, static_cast<int>(w / d));
  const double gw = w / gx;
  const double zspan = zmax - zmin;
  const int gz = std::max(1, static_cast<int>(zspan / d));
  const double gh = zspan / gz;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(gx) * gz);
  disk_.clear();
  disk_.reserve(n);
  const bool periodic_z = !scene_.has_piston();
  const std::uint64_t max_attempts = 1000ull * n + 100000;
  std::uint64_t attempts = 0;
  while (static_cast<int>(disk_.size()) < n) {
    if (++attempts > max_attempts)
      throw InputError("keys 'n', 'width', 'height': could not place " + std::to_string(n) +
                       " disks without overlap (placed " + std::to_string(disk_.size()) + ")");
    const double x = rng.uniform() * w;
    const double z = zmin + rng.uniform() * zspan;
    const int cx = std::min(gx - 1, static_cast<int>(x / gw));
    const int cz = std::min(gz - 1, static_cast<int>((z - zmin) / gh));
    bool free = true;
    for (int ox = -1; ox <= 1 && free; ++ox)
      for (int oz = -1; oz <= 1 && free; ++oz) {
        int ix = (cx + ox + gx) % gx;
        int iz = cz + oz;
        if (periodic_z) iz = (iz + gz) % gz;
        else if (iz < 0 || iz >= gz) continue;
        for (int j : cells[static_cast<std::size_t>(iz) * gx + ix]) {
          double dx = disk_[j].x - x, dz = disk_[j].z - z;
          dx -= w * std::round(dx / w);
          if (periodic_z) dz -= scene_.height * std::round(dz / scene_.height);
          if (dx * dx + dz * dz < d * d * (1 + 1e-9)) {
            free = false;
            break;
          }
        }
      }
    if (!free) continue;
    cells[static_cast<std::size_t>(cz) * gx + cx].push_back(static_cast<int>(disk_.size()));
    disk_.push_back({x, z, 0, 0, 0});
  }
  // Maxwellian velocities at a temperature of the scene's own scale.
  double temperature = 1.0;
  if (scene_.wall == WallKind::thermal) temperature = scene_.wall_temperature;
  if (scene_.wall == WallKind::sawtooth)
    temperature = std::max(scene_.mass * scene_.v_wall * scene_.v_wall, scene_.mass * g_ * d);
  const double sd = std::sqrt(temperature / scene_.mass);
  double px = 0, pz = 0;
  for (auto& disk : disk_) {
    disk.vx = sd * rng.normal();
    disk.vz = sd * rng.normal();
    px += disk.vx;
    pz += disk.vz;
  }
  if (!scene_.has_piston() && n > 1) {  // bulk box: no net drift
    for (auto& disk : disk_) {
      disk.vx -= px / n;
      disk.vz -= pz / n;
    }
  }
}

void Engine::build_grid() {
  const double d = scene_.diameter, w = scene_.width;
  GridShape shape;
  if (scene_.has_piston()) {
    // Cells twice as tall as wide (disks fly far vertically in the dilute column) sized from
    // the density the disks see. At W = 70 d this gives full-width rows, which measured
    // fastest: one column needs no x-crossings at all.
    // The density the disks see is the occupation-weighted mean over a height histogram, not
    // N/(W Z): under a light lid most of the column is nearly empty.
    constexpr int kBins = 64;
    std::vector<double> counts(kBins, 0.0);
    for (const auto& disk : disk_)
      counts[std::clamp(static_cast<int>(disk.z / piston_.z * kBins), 0, kBins - 1)] += 1;
    double seen = 0;  // sum over disks of the number density in their bin
    for (double c : counts) seen += c * c / (w * piston_.z / kBins);
    const double per_disk = scene_.n / std::max(seen, 1e-300);  // area per disk, as seen by the disks
    // Full-width rows if the width allows or if the gas is so dilute that a disk flies across
    // more than half the width between collisions (mean free path ~ area per disk / 2d): then
    // 2D cells pay many x-crossings per collision (22 at W = 210 d, 35 d columns, 0.20 M
    // collisions/s) while a row needs none (0.44 M/s). Rows hold kDisksPerCell disks at
    // W = 70 d and more in wider systems, (W/70)^(2/3) as many: measured best at W = 210 and
    // near best at 700. Otherwise (dense and wide) a 3x3 neighbourhood of 2D cells holding as
    // many disks in all as three rows.
    double area = kDisksPerCell * per_disk;
    double row = std::sqrt(area / kCellAspect);
    const double free_path = per_disk / (2 * d);
    if (tuning_.column_target <= 0 && (w < 1.5 * kCellAspect * row || w <= 2 * free_path)) {
      shape.nx = 1;
      row = area * std::max(1.0, std::pow(w / (70 * d), 2.0 / 3.0)) / w;
    } else if (tuning_.column_target <= 0 && 2 * kCellAspect * std::sqrt(area / 3 / kCellAspect) < free_path) {
      // Wide and dilute: cells of twice kDisksPerCell disks, 1.5 times wider than tall, cut
      // the x-crossings (at W = 7000 d: 140 x 95 d cells 0.110 M collisions/s, 34 x 68 d 0.098).
      row = std::sqrt(2 * area / 1.5);
      shape.nx = std::max(3, static_cast<int>(w / (1.5 * row)));
    } else {
      area /= 3;
      row = std::sqrt(area / kCellAspect);
      const double col = tuning_.column_target > 0 ? tuning_.column_target : kCellAspect * row;
      shape.nx = std::max(1, static_cast<int>(w / std::max(col, d)));
      if (shape.nx == 2 && tuning_.column_target <= 0) shape.nx = 3;  // two columns need the slower 3-image scan
    }
    if (tuning_.row_target > 0) row = tuning_.row_target;
    shape.row_height = std::max(d, row);
    grid_built_z_ = piston_.z;
    shape.nz = std::max(1, static_cast<int>(std::ceil((1.5 * piston_.z + shape.row_height) / shape.row_height)));
    shape.periodic_z = false;
    if (shape.nx == 1 && tuning_.row_target <= 0) {
      shape.row_lo = equal_count_rows(shape.row_height * w / per_disk, shape.row_height);
      shape.nz = static_cast<int>(shape.row_lo.size());
    }
  } else {
    const double density = scene_.n / (w * scene_.height);
    // About one disk per cell measured fastest for 10^4 disks at packing fraction 0.1 once the
    // pair scan was vectorised (0.78 against 0.74 M collisions/s with half a disk, 3.1 events
    // per collision against 4.0; before, half a disk was best).
    const double side = std::max(d, tuning_.column_target > 0 ? tuning_.column_target : std::sqrt(1.0 / density));
    shape.nx = std::max(3, static_cast<int>(w / side));
    shape.nz = std::max(3, static_cast<int>(scene_.height / side));
    shape.row_height = scene_.height / shape.nz;
    shape.periodic_z = true;
    shape.period_z = scene_.height;
  }
  shape.cell_width = w / shape.nx;
  grid_.build(shape, scene_.n);
  for (int i = 0; i < scene_.n; ++i) {
    DiskState& s = disk_[i];
    s.x -= w * std::floor(s.x / w);
    if (s.x >= w) s.x = 0;
    if (shape.periodic_z) {
      s.z -= scene_.height * std::floor(s.z / scene_.height);
      if (s.z >= scene_.height) s.z = 0;
    }
    grid_.insert(i, grid_.cell(grid_.column_of(s.x), grid_.row_of(s.z)));
    sync(i);
  }
  piston_row_ = scene_.has_piston() ? grid_.row_of(piston_.z - radius_) : 0;
  queue_.reset(scene_.n + 1);
  for (int i = 0; i < scene_.n; ++i) predict(i);
  predict_piston_row();
  queue_.rebuild();  // bucket width for the events now at hand
}

// Lower edges of full-width rows holding about `per_row` disks each, so that their heights
// follow the density: a disk then crosses about as many rows per free path (~ 1 / (2 n d))
// wherever it flies. Rows of one height, sized by the mean density the disks see, make the
// disks of the dilute parts cross more (default scene: 5.4 rows per free path against 4.4).
// The count is read off the sorted heights through knots every 4 rows, which smooths the
// noise of a single snapshot; above the gas, rows of the nominal height reach 1.5 Z.
std::vector<double> Engine::equal_count_rows(double per_row, double nominal) const {
  const int n = scene_.n;
  std::vector<double> heights(n);
  for (int i = 0; i < n; ++i) heights[i] = disk_[i].z;
  std::sort(heights.begin(), heights.end());
  const int knot = std::max(1, static_cast<int>(4 * per_row));
  std::vector<double> knot_z{0}, knot_count{0};
  for (int m = knot; m < n; m += knot) {
    knot_z.push_back(heights[m - 1]);
    knot_count.push_back(m);
  }
  knot_z.push_back(heights[n - 1]);
  knot_count.push_back(n);
  // Rows no thinner than a quarter of the nominal height (nor a diameter): a dense spot of
  // the snapshot must not leave a stack of thin rows behind.
  const double thinnest = std::max(scene_.diameter, 0.25 * nominal);
  std::vector<double> lo{0};
  std::size_t seg = 1;
  for (double count = per_row; count < n; count += per_row) {
    while (knot_count[seg] < count) ++seg;
    const double f = (count - knot_count[seg - 1]) / (knot_count[seg] - knot_count[seg - 1]);
    const double z = knot_z[seg - 1] + f * (knot_z[seg] - knot_z[seg - 1]);
    if (z - lo.back() >= thinnest) lo.push_back(z);
  }
  const double top = 1.5 * piston_.z + nominal;
  while (lo.back() + nominal < top) lo.push_back(lo.back() + nominal);
  return lo;
}

// ---------------------------------------------------------------------------------------
// Reads

void Engine::disk_at(int i, double time, double& x, double& z, double& vx, double& vz) const {
  const DiskState& s = disk_[i];
  const double dt = time - s.t;
  x = s.x + s.vx * dt;
  z = s.z + s.vz * dt - 0.5 * g_ * dt * dt;
  vx = s.vx;
  vz = s.vz - g_ * dt;
}

double Engine::piston_height_at(double time) const {
  const double dt = time - piston_.t;
  return piston_.z + piston_.v * dt - 0.5 * g_ * dt * dt;
}

double Engine::piston_velocity_at(double time) const { return piston_.v - g_ * (time - piston_.t); }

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
  return "disk " + std::to_string(i) + " at (" + format_number(x) + ", " + format_number(z) + ") v (" + format_number(vx) + ", " + format_number(vz) +
         ") cell " + std::to_string(grid_.cell_of(i));
}

void Engine::validate() const {
  const double d = scene_.diameter;
  const double tol = 1e-9 * d;
  // Beyond tol, a check allows the coordinates' own round-off: a position of size z holds only
  // ~ulp(z) (6.8e7 d up, in a sawtooth-heated elastic gas, that is 1.5e-8 d).
  auto roundoff = [](double size) { return 8 * std::numeric_limits<double>::epsilon() * size; };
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
      if (zs[i] > zp - radius_ + tol + roundoff(std::max(std::fabs(zs[i]), std::fabs(zp))))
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
  for (int i = 0; i < scene_.n; ++i) {
    const int c = grid_.cell_of(i);
    const int col = grid_.column(c), row = grid_.row(c);
    for (int oz = -1; oz <= 1; ++oz) {
      int r = row + oz;
      if (gs.periodic_z) r = (r + gs.nz) % gs.nz;
      else if (r < 0 || r >= gs.nz) continue;
      for (int ox = -1; ox <= 1; ++ox) {
        const int cc = (col + ox + gs.nx) % gs.nx;
        for (int j : grid_.members(grid_.cell(cc, r))) {
          if (j <= i) continue;
          double dx = xs[j] - xs[i], dz = zs[j] - zs[i];
          dx -= scene_.width * std::round(dx / scene_.width);
          if (gs.periodic_z) dz -= gs.period_z * std::round(dz / gs.period_z);
          const double limit =
              std::max(0.0, d - tol - roundoff(std::max({std::fabs(zs[i]), std::fabs(zs[j]), scene_.width})));
          if (dx * dx + dz * dz < limit * limit)
            throw EngineError("validate: overlap of " + describe(i) + " and " + describe(j) + ", distance " +
                              format_number(std::sqrt(dx * dx + dz * dz)) + when);
        }
      }
    }
  }
  if (!queue_.check()) throw EngineError("validate: event queue out of order" + when);
}

// ---------------------------------------------------------------------------------------
// Prediction

double Engine::piston_contact_time(int i) const {
  double x, z, vx, vz;
  disk_at(i, now_, x, z, vx, vz);
  const double gap = piston_height_at(now_) - radius_ - z;
  return disk_piston_time(gap, vz, piston_velocity_at(now_));
}

namespace {

void offer(Event& best, double dt, EventKind kind, int side, int partner, std::uint64_t partner_count) {
  if (dt < best.time) {
    best.time = dt;
    best.kind = kind;
    best.side = static_cast<std::uint8_t>(side);
    best.partner = partner;
    best.partner_count = partner_count;
  }
}

// `pick ? a : b` on the bits: the compiler makes a branch of a ternary on doubles (baseline
// x86-64 has no blend), which is mispredicted where `pick` is a coin toss.
double select(bool pick, double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint64_t mask = 0 - static_cast<std::uint64_t>(pick);
  const std::uint64_t r = (ua & mask) | (ub & ~mask);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

Event no_event() {
  Event e;
  e.time = kNever;
  e.kind = EventKind::none;
  return e;
}

}  // namespace

// Earliest of the disk's own boundary events (times from now): crossings, wall, piston.
Event Engine::boundary_events(int i, const Kinematics& k) const {
  Event best = no_event();
  const int c = grid_.cell_of(i);
  const int col = grid_.column(c), row = grid_.row(c);
  const GridShape& gs = grid_.shape();
  if (gs.periodic_z) {
    // The bulk box: the crossings ahead in x and in z, chosen without branches (the directions
    // are coin tosses: branches on them were mispredicted half the time); x first, z only if
    // strictly earlier. One column would have no x-crossings.
    const double gap_x = select(k.vx > 0, grid_.x_hi(col) - k.x, k.x - grid_.x_lo(col));
    const double gap_z = select(k.vz > 0, grid_.z_hi(row) - k.z, k.z - grid_.z_lo(row));
    const double tx = gs.nx > 1 ? linear_time(gap_x, std::fabs(k.vx)) : kNever;
    const double tz = linear_time(gap_z, std::fabs(k.vz));
    const int side_x = k.vx > 0 ? side_right : side_left, side_z = k.vz > 0 ? side_up : side_down;
    const bool z_first = tz < tx;
    const double t = select(z_first, tz, tx);
    if (t < kNever) {
      best.time = t;
      best.kind = EventKind::cell_crossing;
      best.side = static_cast<std::uint8_t>(z_first ? side_z : side_x);
    }
    return best;
  }
  // Under a piston. One column: no x-crossings at all; pairs are predicted through every
  // periodic image.
  if (gs.nx > 1) {
    if (k.vx > 0) offer(best, linear_time(grid_.x_hi(col) - k.x, k.vx), EventKind::cell_crossing, side_right, -1, 0);
    else if (k.vx < 0) offer(best, linear_time(k.x - grid_.x_lo(col), -k.vx), EventKind::cell_crossing, side_left, -1, 0);
  }
  // A disk that reaches the row above does so before its apex, so before any fall: the fall
  // (a square root and a division) is needed only when it cannot rise out of the row.
  const double up = row < gs.nz - 1 ? rise_to_level_time(grid_.z_hi(row) - k.z, k.vz, g_) : kNever;
  if (up < kNever) offer(best, up, EventKind::cell_crossing, side_up, -1, 0);
  else if (row > 0)
    offer(best, fall_to_level_time(k.z - grid_.z_lo(row), k.vz, g_), EventKind::cell_crossing, side_down, -1, 0);
  else
    offer(best, fall_to_level_time(k.z - radius_, k.vz, g_), EventKind::disk_wall, 0, -1, 0);
  if (row >= piston_reach_row()) {
    const double gap = piston_height_at(now_) - radius_ - k.z;
    offer(best, disk_piston_time(gap, k.vz, piston_velocity_at(now_)), EventKind::disk_piston, 0, -1, piston_count_);
  }
  return best;
}

// The cell at (unwrapped) column `col`, row `row` of a neighbourhood, with the shift that
// brings its members' images next to the disk where the index wraps; false if there is no
// such cell (below the wall or above the top row under a piston).
bool Engine::neighbour_cell(int col, int row, CellRef& ref) const {
  const GridShape& gs = grid_.shape();
  ref.shift_x = ref.shift_z = 0;
  if (gs.periodic_z) {
    if (row < 0) { row += gs.nz; ref.shift_z = -gs.period_z; }
    else if (row >= gs.nz) { row -= gs.nz; ref.shift_z = gs.period_z; }
  } else if (row < 0 || row >= gs.nz) {
    return false;
  }
  if (gs.nx >= 3) {
    if (col < 0) { col += gs.nx; ref.shift_x = -scene_.width; }
    else if (col >= gs.nx) { col -= gs.nx; ref.shift_x = scene_.width; }
  } else {
    col = 0;
  }
  ref.cell = grid_.cell(col, row);
  return true;
}

// Disk-disk candidates of disk i in the given cells of its neighbourhood (two or more
// columns; one column is scan_rows'). With three or more columns a neighbour's image is the
// one in that cell (the cell's shift). With two columns both are scanned and each neighbour is
// tried through the images dx - W, dx, dx + W: both disks stay in [0, W) until their next
// wrap, a crossing that predicts again.
//
// The vectorised filter (core/pair_scan.hpp) drops the partners that certainly miss, the exact
// scalar solver decides the rest, offered in cell and member order as a plain loop would (the
// earliest wins, ties to the first): the same trajectory.
//
// Inlined into each caller: the loops' trip counts (9 cells in a prediction, 3 after a
// crossing) are then predictable per call site, as one shared loop's were not.
[[gnu::always_inline]] inline void Engine::scan_cells(int i, const CellRef* cells, int cell_count, const Kinematics& k,
                                                      Event& best) const {
  const GridShape& gs = grid_.shape();
  const double d = scene_.diameter, w = scene_.width;
  // Partner j's image (shifted by shift_x, shift_z) through the exact solver.
  auto try_partner = [&](int j, double shift_x, double shift_z) __attribute__((always_inline)) {
    if (j == i) return;  // the disk itself (no relative motion: the filters drop it anyway)
    double xj, zj, vxj, vzj;
    disk_at(j, now_, xj, zj, vxj, vzj);
    offer(best, disk_disk_time(xj + shift_x - k.x, zj + shift_z - k.z, vxj - k.vx, vzj - k.vz, d),
          EventKind::disk_disk, 0, j, count_[j]);
  };
  if (gs.nx == 2) {
    for (int c = 0; c < cell_count; ++c)
      for (int cc = 0; cc < gs.nx; ++cc)
        for (int j : grid_.members(grid_.cell(cc, grid_.row(cells[c].cell))))
          for (int image = -1; image <= 1; ++image) try_partner(j, image * w, cells[c].shift_z);
    return;
  }
  const ScanOrigin o{k.x, k.z, k.vx, k.vz, now_, g_, d, w};
  constexpr int kChunk = 64;  // lanes per filter call: the survivors fit one 64-bit mask
  if (grid_.mirrored()) {
    // 2D cells of many disks under a piston (wide columns): filter straight from each cell's
    // mirrored states, in cell and member order as the gather below would. At N = 42000 the
    // gather's reads of disks scattered through memory had made an event cost 2.5 times one
    // at N = 4200.
    // The cells' states are asked for all at once first, so their cache misses overlap instead
    // of stalling one filter call after another (at N = 42000 the first load of each call had
    // taken 46% of the filter's time): 1.14x there (median of 9 alternating runs).
    for (int c = 0; c < cell_count; ++c) grid_.prefetch_states(cells[c].cell);
    for (int c = 0; c < cell_count; ++c) {
      const CellRef& ref = cells[c];
      const PartnerStates all = grid_.states(ref.cell);
      const std::vector<int>& members = grid_.members(ref.cell);
      for (int start = 0; start < all.count; start += kChunk) {
        const PartnerStates part = all.slice(start, std::min(kChunk, all.count - start));
        std::uint64_t survivors = pair_candidates_shifted(o, part, ref.shift_x, ref.shift_z);
        if (part.count < kChunk) survivors &= (std::uint64_t{1} << part.count) - 1;
        for (; survivors; survivors &= survivors - 1)
          try_partner(members[start + __builtin_ctzll(survivors)], ref.shift_x, ref.shift_z);
      }
    }
    return;
  }
  // Small 2D cells (about one disk each): gather the whole neighbourhood into one batch. Each
  // cell's first members are copied as a block of Grid::kFirst and its count added: a loop
  // over a cell's 0, 1 or 2 members mispredicted its exit in most cells. The disk itself goes
  // along (the filter drops it: no relative motion), and the states are gathered in one loop.
  constexpr int kRoom = kChunk + Grid::kFirst + PartnerStates::kLanes;  // a block and padding past the last lane
  struct Batch {
    double x[kRoom], z[kRoom], vx[kRoom], vz[kRoom], t[kRoom], sx[kRoom], sz[kRoom];
    int id[kRoom];
    int count = 0;
  } b;
  auto finish = [&] {
    for (int n = 0; n < b.count; ++n) {
      const DiskState& s = disk_[b.id[n]];
      b.x[n] = s.x, b.z[n] = s.z, b.vx[n] = s.vx, b.vz[n] = s.vz, b.t[n] = s.t;
    }
    // On to whole vectors: copies of lane 0 in the next kLanes - 1 lanes (straight-line stores).
    static_assert(PartnerStates::kLanes == 4, "three lanes of padding");
    const int end = b.count;
    for (double* a : {b.x, b.z, b.vx, b.vz, b.t, b.sx, b.sz}) a[end] = a[end + 1] = a[end + 2] = a[0];
    std::uint64_t survivors = pair_candidates(o, {b.x, b.z, b.vx, b.vz, b.t, b.count}, b.sx, b.sz);
    if (b.count < kChunk) survivors &= (std::uint64_t{1} << b.count) - 1;
    for (; survivors; survivors &= survivors - 1) {
      // (written out, not try_partner: through the lambda this hot loop measured 2% slower)
      const int n = __builtin_ctzll(survivors);
      const int j = b.id[n];
      if (j == i) continue;  // (filtered out anyway)
      double xj, zj, vxj, vzj;
      disk_at(j, now_, xj, zj, vxj, vzj);
      offer(best, disk_disk_time(xj + b.sx[n] - k.x, zj + b.sz[n] - k.z, vxj - k.vx, vzj - k.vz, d),
            EventKind::disk_disk, 0, j, count_[j]);
    }
    b.count = 0;
  };
  for (int c = 0; c < cell_count; ++c) {
    const CellRef& ref = cells[c];
    const int* first = grid_.first_members(ref.cell);
    const int count = first[Grid::kCountSlot];
    if (count <= Grid::kFirst) {
      if (b.count + Grid::kFirst > kChunk) finish();
      std::memcpy(b.id + b.count, first, sizeof(int) * Grid::kFirst);
      double* sx = b.sx + b.count;
      double* sz = b.sz + b.count;
      for (int q = 0; q < Grid::kFirst; ++q) sx[q] = ref.shift_x;
      for (int q = 0; q < Grid::kFirst; ++q) sz[q] = ref.shift_z;
      b.count += count;
    } else {
      for (int j : grid_.members(ref.cell)) {
        if (b.count == kChunk) finish();
        const int n = b.count++;
        b.id[n] = j, b.sx[n] = ref.shift_x, b.sz[n] = ref.shift_z;
      }
    }
  }
  if (b.count) finish();
}

// Full-width rows lo..hi (one column under a piston: a cell is a row, and no shifts): every
// partner through all its periodic images (disk_disk_time_periodic_x), filtered straight from
// the rows' mirrored states. The usual case puts the rows' survivors side by side in one mask,
// visited in row and member order (a loop per row mispredicted its exit once per row); rows
// of more disks go in chunks of 64. Separate from scan_cells: the general neighbourhood's
// bookkeeping (cell references, wraps, shifts) had cost ~5% of the default scene.
[[gnu::always_inline]] inline void Engine::scan_rows(int i, int lo, int hi, const Kinematics& k, Event& best) const {
  const double d = scene_.diameter, w = scene_.width;
  const ScanOrigin o{k.x, k.z, k.vx, k.vz, now_, g_, d, w};
  constexpr int kChunk = 64;  // lanes per filter call: the survivors fit one 64-bit mask
  auto try_partner = [&](int j) __attribute__((always_inline)) {
    if (j == i) return;  // the disk itself (no relative motion: filtered out anyway)
    double xj, zj, vxj, vzj;
    disk_at(j, now_, xj, zj, vxj, vzj);
    offer(best, disk_disk_time_periodic_x(xj - k.x, zj - k.z, vxj - k.vx, vzj - k.vz, d, w), EventKind::disk_disk, 0,
          j, count_[j]);
  };
  PartnerStates rows[3];
  int total = 0;
  for (int r = lo; r <= hi; ++r) {
    rows[r - lo] = grid_.states(r);
    total += rows[r - lo].count;
  }
  const int n = hi - lo + 1;
  if (total <= kChunk) {
    // One filter call for a prediction's rows (each call costs ~40 instructions of its own);
    // a crossing's single row goes straight to the one-row filter, so that the loop over
    // rows inside keeps a predictable trip count.
    int first[3] = {0, kChunk, kChunk};  // bit of each row's first member
    std::uint64_t survivors = 0;
    if (n == 1) {
      survivors = periodic_x_candidates(o, rows[0]);
      if (rows[0].count < kChunk) survivors &= (std::uint64_t{1} << rows[0].count) - 1;
    } else {
      survivors = periodic_x_candidates_rows(o, rows, n, first);
    }
    for (; survivors; survivors &= survivors - 1) {
      const int bit = __builtin_ctzll(survivors);
      const int r = (bit >= first[1]) + (bit >= first[2]);
      try_partner(grid_.members(lo + r)[bit - first[r]]);
    }
    return;
  }
  for (int r = 0; r < n; ++r) {
    const PartnerStates& all = rows[r];
    const std::vector<int>& members = grid_.members(lo + r);
    for (int start = 0; start < all.count; start += kChunk) {
      const PartnerStates part = all.slice(start, std::min(kChunk, all.count - start));
      // The few survivors as bits, visited without a branch per partner.
      std::uint64_t survivors = periodic_x_candidates(o, part);
      if (part.count < kChunk) survivors &= (std::uint64_t{1} << part.count) - 1;
      for (; survivors; survivors &= survivors - 1) try_partner(members[start + __builtin_ctzll(survivors)]);
    }
  }
}

Engine::Kinematics Engine::kinematics(int i) const {
  Kinematics k;
  disk_at(i, now_, k.x, k.z, k.vx, k.vz);
  return k;
}

// Keeps the disk's best pair event (`pair`, time from now) and puts the earlier of it and its
// boundary event into its queue slot.
void Engine::schedule(int i, Event pair, const Kinematics& k) {
  pair.time += now_;
  best_pair_[i] = pair;
  Event e = boundary_events(i, k);
  e.time += now_;
  if (best_pair_[i].time < e.time) e = best_pair_[i];
  events_[i] = e;
  queue_.update(i, e.time);
}

void Engine::predict(int i) {
  const Kinematics k = kinematics(i);
  const int c = grid_.cell_of(i);
  const GridShape& gs = grid_.shape();
  if (gs.nx == 1) {  // full-width rows: a cell is a row
    Event pair = no_event();
    scan_rows(i, std::max(c - 1, 0), std::min(c + 1, gs.nz - 1), k, pair);
    schedule(i, pair, k);
    return;
  }
  const int col = grid_.column(c), row = grid_.row(c);
  const int columns = gs.nx >= 3 ? 1 : 0;  // neighbour columns each side
  CellRef cells[9];
  int count = 0;
  if (columns && col > 0 && col < gs.nx - 1 && row > 0 && row < gs.nz - 1) {
    // Away from the edges (most cells of the bulk box): no wraps, no shifts.
    for (int oz = -1; oz <= 1; ++oz)
      for (int ox = -1; ox <= 1; ++ox) cells[count++] = {c + oz * gs.nx + ox, 0.0, 0.0};
  } else {
    for (int oz = -1; oz <= 1; ++oz)
      for (int ox = -columns; ox <= columns; ++ox) count += neighbour_cell(col + ox, row + oz, cells[count]);
  }
  Event pair = no_event();
  scan_cells(i, cells, count, k, pair);
  schedule(i, pair, k);
}

// After a crossing the disk keeps its best pair event found so far (if its partner has not
// collided since) and scans only the cells that just came into its neighbourhood.
void Engine::predict_after_crossing(int i, int side) {
  const GridShape& gs = grid_.shape();
  const bool x_side = side == side_right || side == side_left;
  Event pair = best_pair_[i];
  if ((x_side && gs.nx < 3) || (pair.kind == EventKind::disk_disk && count_[pair.partner] != pair.partner_count)) {
    predict(i);
    return;
  }
  pair.time -= now_;  // the scans work in times from now
  const Kinematics k = kinematics(i);
  const int c = grid_.cell_of(i);
  if (gs.nx == 1) {  // full-width rows (a cell is a row): only row crossings
    const int new_row = c + (side == side_up ? 1 : -1);
    if (new_row >= 0 && new_row < gs.nz) scan_rows(i, new_row, new_row, k, pair);
    schedule(i, pair, k);
    return;
  }
  const int col = grid_.column(c), row = grid_.row(c);
  CellRef cells[3];
  int count = 0;
  if (x_side) {
    const int new_col = col + (side == side_right ? 1 : -1);
    for (int oz = -1; oz <= 1; ++oz) count += neighbour_cell(new_col, row + oz, cells[count]);
  } else {
    const int new_row = row + (side == side_up ? 1 : -1);
    const int columns = gs.nx >= 3 ? 1 : 0;
    for (int ox = -columns; ox <= columns; ++ox) count += neighbour_cell(col + ox, new_row, cells[count]);
  }
  scan_cells(i, cells, count, k, pair);
  schedule(i, pair, k);
}

void Engine::predict_piston_row() {
  Event e;
  e.time = kNever;
  e.kind = EventKind::none;
  if (scene_.has_piston()) {
    const double reach = piston_height_at(now_) - radius_;
    const double v = piston_velocity_at(now_);
    const GridShape& gs = grid_.shape();
    if (piston_row_ < gs.nz - 1) {
      const double t = rise_to_level_time(grid_.z_hi(piston_row_) - reach, v, g_);
      if (t < e.time) { e.time = t; e.kind = EventKind::piston_row; e.side = side_up; }
    }
    if (piston_row_ > 0) {
      const double t = fall_to_level_time(reach - grid_.z_lo(piston_row_), v, g_);
      if (t < e.time) { e.time = t; e.kind = EventKind::piston_row; e.side = side_down; }
    }
    e.time += now_;
  }
  events_[scene_.n] = e;
  queue_.update(scene_.n, e.time);
}

// A disk of a row that has just come within the piston's reach (its predictions did not look
// for the piston): it may hit the piston before its own next event. One still holding a piston
// contact from an earlier time in reach is predicted again.
void Engine::refresh_piston_contact(int i) {
  if (events_[i].kind == EventKind::disk_piston) {
    predict(i);
    return;
  }
  const double t = now_ + piston_contact_time(i);
  if (t < events_[i].time) {
    Event e;
    e.time = t;
    e.kind = EventKind::disk_piston;
    e.partner_count = piston_count_;
    events_[i] = e;
    queue_.update(i, t);
  }
}

void Engine::reset_predictions() {
  for (int i = 0; i < scene_.n; ++i) predict(i);
  predict_piston_row();
  queue_.rebuild();  // bucket width for the events now at hand (times moved in a rebase)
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
    throw EngineError("event of body " + std::to_string(slot) + " at t = " + format_number(t) + " before now = " + format_number(now_));
  if (t == now_) {
    if (++events_at_same_time_ > kMaxEventsAtOneTime)
      throw EngineError("deadlock: more than " + std::to_string(kMaxEventsAtOneTime) + " events at t = " + format_number(now_) +
                        ", last at " + describe(std::min(slot, scene_.n - 1)) +
                        " (inelastic collapse? try the TC model, key tc)");
  } else {
    events_at_same_time_ = 0;
  }
  now_ = t;
  const Event e = events_[slot];
  if (slot == scene_.n) {
    do_piston_row(e.side);
  } else {
    switch (e.kind) {
      case EventKind::disk_disk: do_pair(slot, e.partner); break;
      case EventKind::disk_wall: do_wall(slot); break;
      case EventKind::disk_piston: do_piston(slot); break;
      case EventKind::cell_crossing: do_crossing(slot, e.side); break;
      default:
        throw EngineError("event of unexpected kind " + std::to_string(static_cast<int>(e.kind)) + " for " +
                          describe(slot));
    }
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
    if (scene_.tc > 0 && alpha < 1 && (now_ - last_collision_[i] < scene_.tc || now_ - last_collision_[j] < scene_.tc)) {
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
      if (++col == gs.nx) { col = 0; s.x -= scene_.width; }
      break;
    case side_left:
      if (--col < 0) { col = gs.nx - 1; s.x += scene_.width; }
      break;
    case side_up:
      if (++row == gs.nz) { row = 0; s.z -= gs.period_z; }
      break;
    case side_down:
      if (--row < 0) { row = gs.nz - 1; s.z += gs.period_z; }
      break;
    default: throw EngineError("crossing with bad side for " + describe(i));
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

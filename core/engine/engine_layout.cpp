// The engine's start (random placement, Maxwellian velocities), the layout of its cell grid
// (full-width rows, 2D cells under a piston, or the bulk box's cells, sized from the density
// the disks see) and the disks' memory order (renumbering along the cells' curve).
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "core/engine/cell_order.hpp"
#include "core/engine/constants.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/periodic.hpp"
#include "core/engine/portable_math.hpp"

namespace vp {

namespace {

constexpr double kInitialPacking = 0.02;  // packing fraction of the random start under a piston
constexpr double kDisksPerCell = 8.0;     // cell area in units of the mean area per disk under the piston
constexpr double kCellAspect = 0.5;       // cell width over row height under the piston

}  // namespace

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
  // Random sequential addition. The overlap test looks up a scratch grid of cells no wider
  // than d/sqrt(2): two centres in one cell would be closer than d, so a cell holds at most one
  // disk and is a single int, and the cells within `reach` of a candidate's hold every disk
  // that could overlap it. (Cells of side d with a list each made a start of 10^6 disks spend
  // seconds on allocations and scattered reads.) The candidates and the test are as they
  // were: the same disks are placed.
  const double side = d / std::sqrt(2.0);
  const double zspan = zmax - zmin;
  const int gx = std::max(1, static_cast<int>(std::ceil(w / side)));
  const int gz = std::max(1, static_cast<int>(std::ceil(zspan / side)));
  const double gw = w / gx, gh = zspan / gz;
  const double contact2 = d * d * (1 + 1e-9);  // squared distance below which disks overlap
  const int reach_x = static_cast<int>(std::sqrt(contact2) / gw) + 1;
  const int reach_z = static_cast<int>(std::sqrt(contact2) / gh) + 1;
  std::vector<int> occupant(static_cast<std::size_t>(gx) * gz, -1);
  disk_.clear();
  disk_.reserve(n);
  const bool periodic_z = !scene_.has_piston();
  const std::uint64_t max_attempts = 1000ull * n + 100000;
  std::uint64_t attempts = 0;
  auto overlaps_any = [&](double x, double z, int cx, int cz) {
    for (int oz = -reach_z; oz <= reach_z; ++oz) {
      int iz = cz + oz;
      if (periodic_z)
        iz = ((iz % gz) + gz) % gz;
      else if (iz < 0 || iz >= gz)
        continue;
      for (int ox = -reach_x; ox <= reach_x; ++ox) {
        const int ix = (((cx + ox) % gx) + gx) % gx;
        const int j = occupant[static_cast<std::size_t>(iz) * gx + ix];
        if (j < 0) continue;
        const double dx = nearest_image(disk_[j].x - x, w);
        const double dz = periodic_z ? nearest_image(disk_[j].z - z, scene_.height) : disk_[j].z - z;
        if (dx * dx + dz * dz < contact2) return true;
      }
    }
    return false;
  };
  while (static_cast<int>(disk_.size()) < n) {
    if (++attempts > max_attempts)
      throw InputError("keys 'n', 'width', 'height': could not place " + std::to_string(n) +
                       " disks without overlap (placed " + std::to_string(disk_.size()) + ")");
    const double x = rng.uniform() * w;
    const double z = zmin + rng.uniform() * zspan;
    const int cx = std::min(gx - 1, static_cast<int>(x / gw));
    const int cz = std::min(gz - 1, static_cast<int>((z - zmin) / gh));
    if (overlaps_any(x, z, cx, cz)) continue;
    int& cell = occupant[static_cast<std::size_t>(cz) * gx + cx];
    if (cell >= 0) throw EngineError("place_random: two disks in one scratch cell (cells too wide)");
    cell = static_cast<int>(disk_.size());
    disk_.push_back(DiskRecord{{x, z, 0, 0, 0}, 0, 0, 0});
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
    for (const auto& disk : disk_) counts[std::clamp(static_cast<int>(disk.z / piston_.z * kBins), 0, kBins - 1)] += 1;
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
    bool rows_follow_density = false;  // rows of equal counts (equal_count_rows), not of equal heights
    if (tuning_.column_target <= 0 && (w < 1.5 * kCellAspect * row || w <= 2 * free_path)) {
      shape.nx = 1;
      rows_follow_density = true;
      const double widths = w / (70 * d);  // (W/70d)^(2/3), from + - * / alone (portable_math.hpp)
      row = area * std::max(1.0, portable_cbrt(widths * widths)) / w;
    } else if (tuning_.column_target <= 0 && 2 * kCellAspect * std::sqrt(area / 3 / kCellAspect) < free_path) {
      // Wide and dilute: cells of twice kDisksPerCell disks, 1.5 times wider than tall, cut
      // the x-crossings (at W = 7000 d: 140 x 95 d cells 0.110 M collisions/s, 34 x 68 d 0.098).
      // Their rows too hold equal counts, as full-width rows do: at N = 42000, W = 7000 d the
      // dense rows' cells then hold fewer partners per scan (2.4% fewer instructions per
      // collision; docs/PERFORMANCE.md, session 24).
      row = std::sqrt(2 * area / 1.5);
      shape.nx = std::max(3, static_cast<int>(w / (1.5 * row)));
      rows_follow_density = true;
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
    if (rows_follow_density && tuning_.row_target <= 0) {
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
    s.x = wrap_periodic(s.x, w);
    if (s.x >= w) s.x = 0;
    if (shape.periodic_z) {
      s.z = wrap_periodic(s.z, scene_.height);
      if (s.z >= scene_.height) s.z = 0;
    }
    grid_.insert(i, grid_.cell(grid_.column_of(s.x), grid_.row_of(s.z)));
    sync(i);
  }
  piston_row_ = scene_.has_piston() ? grid_.row_of(piston_.z - radius_) : 0;
  cell_curve_.clear();  // of the old shape (the next renumbering makes it again)
  reset_calendars();
  // In cell order: neighbouring predictions read the same cells, which stay in cache (in index
  // order a large box reads its disks' neighbourhoods from all over memory). The calendar's
  // order is (time, slot) whatever the order of updates, so the trajectory is the same.
  for (int c = 0; c < grid_.cells(); ++c)
    for (int i : grid_.members(c)) predict(i);
  predict_piston_row();
  rebuild_calendars();  // bucket width for the events now at hand
}

// Lower edges of rows (full-width, or of a wide, dilute column's 2D cells) holding about
// `per_row` disks each, so that their heights follow the density: a disk then crosses about
// as many rows per free path (~ 1 / (2 n d)) wherever it flies. Rows of one height, sized by
// the mean density the disks see, make the disks of the dilute parts cross more (default
// scene: 5.4 rows per free path against 4.4). The count is read off the sorted heights through
// knots every 4 rows, which smooths the noise of a single snapshot; above the gas, rows of the
// nominal height reach 1.5 Z.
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

// The disks' records into the cells' curve order, cell by cell and each cell's members in
// their slots' order, and every index that names a disk renamed with them: the per-disk
// arrays, the partners of the predictions, the cells' members, the calendar's slots, the ids.
// Nothing moves and no prediction changes; only ties in the calendar (to the lower slot) may
// pop in another order.
void Engine::renumber() {
  const int n = scene_.n;
  if (cell_curve_.empty()) cell_curve_ = cells_in_curve_order(grid_.shape().nx, grid_.shape().nz);
  std::vector<int> old_of_new;
  old_of_new.reserve(static_cast<std::size_t>(n));
  for (int c : cell_curve_)
    for (int i : grid_.members(c)) old_of_new.push_back(i);
  std::vector<int> new_of_old(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) new_of_old[static_cast<std::size_t>(old_of_new[k])] = k;
  auto permute = [&old_of_new](auto& per_disk) {
    std::remove_reference_t<decltype(per_disk)> out(per_disk.size());
    for (std::size_t k = 0; k < old_of_new.size(); ++k) out[k] = per_disk[static_cast<std::size_t>(old_of_new[k])];
    for (std::size_t k = old_of_new.size(); k < per_disk.size(); ++k) out[k] = per_disk[k];  // the piston's slot
    per_disk.swap(out);
  };
  permute(disk_);
  permute(external_id_);
  permute(events_);
  permute(best_pair_);
  const auto rename = [&new_of_old](Event& e) {
    if (e.partner >= 0) e.partner = new_of_old[static_cast<std::size_t>(e.partner)];
  };
  for (Event& e : events_) rename(e);
  for (Event& e : best_pair_) rename(e);
  rename(last_event_);
  if (last_event_body_ >= 0 && last_event_body_ < n)
    last_event_body_ = new_of_old[static_cast<std::size_t>(last_event_body_)];
  index_ids();
  grid_.renumber(new_of_old);
  if (!by_domains_) queue_.renumber(old_of_new);
  if (by_domains_) {  // the bodies' names in the domains' calendars, and their places there
    std::fill(domain_slot_of_.begin(), domain_slot_of_.end(), -1);
    for (DomainCalendar& q : domain_queues_) q.rename(new_of_old);
  }
  events_since_renumber_ = 0;
  ++renumberings_;
  if (time_schedule_) set_renumber_time(counters_.events - events_at_renumber_);
}

bool Engine::index_ids() {
  const int n = scene_.n;
  internal_index_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int id = external_id_[static_cast<std::size_t>(i)];
    if (id < 0 || id >= n || internal_index_[static_cast<std::size_t>(id)] != -1) return false;
    internal_index_[static_cast<std::size_t>(id)] = i;
  }
  return true;
}

}  // namespace vp

// The engine's checks: validate() (no overlap, every disk between the wall and the piston and
// in its cell, the cells' copies exact, the calendar in order) and the text that names a body
// in an error.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/engine/contact.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/format.hpp"
#include "core/engine/periodic.hpp"

namespace vp {

namespace {

// Beyond 1e-9 d, validate() allows the coordinates' own round-off: a position of size z holds
// only ~ulp(z) (6.8e7 d up, in a sawtooth-heated elastic gas, that is 1.5e-8 d).
double position_roundoff(double size) {
  return 8 * std::numeric_limits<double>::epsilon() * size;
}

}  // namespace

std::string Engine::describe(int i) const {
  double x, z, vx, vz;
  motion_at(i, now_, x, z, vx, vz);
  return "disk " + std::to_string(external_id_[static_cast<std::size_t>(i)]) + " at (" + format_number(x) + ", " +
         format_number(z) + ") v (" + format_number(vx) + ", " + format_number(vz) + ") cell " +
         std::to_string(grid_.cell_of(i));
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
    motion_at(i, now_, xs[i], zs[i], vx, vz);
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
  if (!by_domains_ && !queue_.check()) throw EngineError("validate: event queue out of order" + when);
  for (std::size_t k = 0; k < domain_queues_.size(); ++k)
    if (!domain_queues_[k].check())
      throw EngineError("validate: domain " + std::to_string(k) + "'s event queue out of order" + when);
  for (int slot = 0; by_domains_ && slot <= scene_.n; ++slot) {
    const int own = slot == scene_.n ? 0 : domain_map_.domain_of(grid_.cell_of(slot));
    for (int k = 0; k < domain_map_.domains(); ++k) {
      const double t = domain_queues_[static_cast<std::size_t>(k)].time_of(slot);
      if (k == own ? t != events_[static_cast<std::size_t>(slot)].time : t < kNever)
        throw EngineError("validate: slot " + std::to_string(slot) + " in the calendar of domain " + std::to_string(k) +
                          (k == own ? " has a time (" + format_number(t) + ") other than its event's (" +
                                          format_number(events_[static_cast<std::size_t>(slot)].time) + ")"
                                    : ", not its own domain's") +
                          " (cell depth " +
                          std::to_string(slot < scene_.n ? domain_map_.depth_of(grid_.cell_of(slot)) : -1) + ")" +
                          when);
    }
  }
  for (int i = 0; i < scene_.n; ++i) {
    const int id = external_id_[static_cast<std::size_t>(i)];
    if (id < 0 || id >= scene_.n || internal_index_[static_cast<std::size_t>(id)] != i)
      throw EngineError("validate: the disks' ids and indices disagree at index " + std::to_string(i) + when);
  }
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
        const double dx = nearest_image(cells.x[b] - xi, w);
        const double dz = gs.periodic_z ? nearest_image(cells.z[b] - zi, gs.period_z) : cells.z[b] - zi;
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

}  // namespace vp

// Predictions: each body's earliest event (boundary events, and disk-disk collisions found by
// one of the pair scans below), put into its calendar slot.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/engine/contact.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/pair_scan.hpp"

namespace vp {

double Engine::piston_contact_time(int i) const {
  double x, z, vx, vz;
  motion_at(i, now_, x, z, vx, vz);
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

constexpr int kFilterChunk = 64;  // lanes per filter call: the survivors fit one 64-bit mask

Event no_event() {
  Event e;
  e.time = kNever;
  e.kind = EventKind::none;
  return e;
}

}  // namespace

// Earliest of the disk's own boundary events (times from now): crossings, wall, piston.
Event Engine::boundary_events(int i, const Kinematics& k, double now) const {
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
    if (k.vx > 0)
      offer(best, linear_time(grid_.x_hi(col) - k.x, k.vx), EventKind::cell_crossing, side_right, -1, 0);
    else if (k.vx < 0)
      offer(best, linear_time(k.x - grid_.x_lo(col), -k.vx), EventKind::cell_crossing, side_left, -1, 0);
  }
  // A disk that reaches the row above does so before its apex, so before any fall: the fall
  // (a square root and a division) is needed only when it cannot rise out of the row.
  const double up = row < gs.nz - 1 ? rise_to_level_time(grid_.z_hi(row) - k.z, k.vz, g_) : kNever;
  if (up < kNever)
    offer(best, up, EventKind::cell_crossing, side_up, -1, 0);
  else if (row > 0)
    offer(best, fall_to_level_time(k.z - grid_.z_lo(row), k.vz, g_), EventKind::cell_crossing, side_down, -1, 0);
  else
    offer(best, fall_to_level_time(k.z - radius_, k.vz, g_), EventKind::disk_wall, 0, -1, 0);
  if (row >= piston_reach_row()) {
    const double gap = piston_height_at(now) - radius_ - k.z;
    offer(best, disk_piston_time(gap, k.vz, piston_velocity_at(now)), EventKind::disk_piston, 0, -1, piston_count_);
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
    if (row < 0) {
      row += gs.nz;
      ref.shift_z = -gs.period_z;
    } else if (row >= gs.nz) {
      row -= gs.nz;
      ref.shift_z = gs.period_z;
    }
  } else if (row < 0 || row >= gs.nz) {
    return false;
  }
  if (gs.nx >= 3) {
    if (col < 0) {
      col += gs.nx;
      ref.shift_x = -scene_.width;
    } else if (col >= gs.nx) {
      col -= gs.nx;
      ref.shift_x = scene_.width;
    }
  } else {
    col = 0;
  }
  ref.cell = grid_.cell(col, row);
  return true;
}

// ---- the pair scans ----------------------------------------------------------------------
// Each finds disk i's earliest disk-disk collision among its neighbours. A vectorised filter
// (core/pair_scan.hpp) drops the partners that certainly miss; the exact scalar solver
// (try_partner) decides the rest, offered in cell and member order as a plain loop would
// (the earliest wins, ties to the first): every strategy gives the same trajectory as a
// brute-force scan. Each is inlined into its callers: the loops' trip counts (9 cells or 3
// rows in a prediction, 3 cells or 1 row after a crossing) are then predictable per call site.

// Partner j's image (shifted by shift_x, shift_z) through the exact solver; with
// all_images_x, every periodic image in x at once (one full-width column, no shift). The
// disk itself is skipped (no relative motion: the filters drop it anyway).
template <bool all_images_x>
[[gnu::always_inline]] inline void Engine::try_partner(int i, int j, double shift_x, double shift_z,
                                                       const Kinematics& k, double now, Event& best) const {
  if (j == i) return;
  double xj, zj, vxj, vzj;
  motion_at(j, now, xj, zj, vxj, vzj);
  double dt;
  if constexpr (all_images_x)
    dt = disk_disk_time_periodic_x(xj - k.x, zj - k.z, vxj - k.vx, vzj - k.vz, scene_.diameter, scene_.width);
  else
    dt = disk_disk_time(xj + shift_x - k.x, zj + shift_z - k.z, vxj - k.vx, vzj - k.vz, scene_.diameter);
  offer(best, dt, EventKind::disk_disk, 0, j, disk_[j].count);
}

// Used with two columns (a width of 2 to 3 cells): both columns of each row are scanned and
// each neighbour is tried through the images dx - W, dx, dx + W (both disks stay in [0, W)
// until their next wrap, a crossing that predicts again). No filter: the layout is rare (the
// grid avoids it unless a column width is asked for).
[[gnu::always_inline]] inline void Engine::scan_two_columns(int i, const CellRef* cells, int cell_count,
                                                            const Kinematics& k, double now, Event& best) const {
  const double w = scene_.width;
  for (int c = 0; c < cell_count; ++c)
    for (int cc = 0; cc < 2; ++cc)
      for (int j : grid_.members(grid_.cell(cc, grid_.row(cells[c].cell))))
        for (int image = -1; image <= 1; ++image) try_partner<false>(i, j, image * w, cells[c].shift_z, k, now, best);
}

// Used for 2D cells of many disks under a piston (wide columns): filtered straight from each
// cell's mirrored states, one shift per cell: a gather of disks scattered through memory
// would pay a cache miss per partner in a wide column. The cells' states are asked for all at
// once first, so that their cache misses overlap instead of stalling one filter call after
// another.
[[gnu::always_inline]] inline void Engine::scan_mirrored_cells(int i, const CellRef* cells, int cell_count,
                                                               const Kinematics& k, double now, Event& best) const {
  const ScanOrigin o{k.x, k.z, k.vx, k.vz, now, g_, scene_.diameter, scene_.width};
  for (int c = 0; c < cell_count; ++c) grid_.prefetch_states(cells[c].cell);
  for (int c = 0; c < cell_count; ++c) {
    const CellRef& ref = cells[c];
    const PartnerStates all = grid_.states(ref.cell);
    const Grid::Members members = grid_.members(ref.cell);
    for (int start = 0; start < all.count; start += kFilterChunk) {
      const PartnerStates part = all.slice(start, std::min(kFilterChunk, all.count - start));
      std::uint64_t survivors = pair_candidates_shifted(o, part, ref.shift_x, ref.shift_z);
      for (; survivors; survivors &= survivors - 1)
        try_partner<false>(i, members[start + __builtin_ctzll(survivors)], ref.shift_x, ref.shift_z, k, now, best);
    }
  }
}

// Used for small 2D cells (about one disk each: the bulk box, dense wide columns): the whole
// neighbourhood is gathered into one batch and filtered there. Each cell's first members are
// copied as a block of Grid::kFirst and its count added (a loop over a cell's 0, 1 or 2
// members mispredicted its exit in most cells); the disk itself goes along (the filter drops
// it) and the states are gathered in one loop.
[[gnu::always_inline]] inline void Engine::scan_gathered_cells(int i, const CellRef* cells, int cell_count,
                                                               const Kinematics& k, double now, Event& best) const {
  const ScanOrigin o{k.x, k.z, k.vx, k.vz, now, g_, scene_.diameter, scene_.width};
  constexpr int kRoom = kFilterChunk + Grid::kFirst + PartnerStates::kLanes;  // a block and padding past the last lane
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
    for (; survivors; survivors &= survivors - 1) {
      const int n = __builtin_ctzll(survivors);
      try_partner<false>(i, b.id[n], b.sx[n], b.sz[n], k, now, best);
    }
    b.count = 0;
  };
  for (int c = 0; c < cell_count; ++c) {
    const CellRef& ref = cells[c];
    const int* first = grid_.first_members(ref.cell);
    const int count = grid_.count(ref.cell);
    if (count <= Grid::kFirst) {
      if (b.count + Grid::kFirst > kFilterChunk) finish();
      std::memcpy(b.id + b.count, first, sizeof(int) * Grid::kFirst);
      double* sx = b.sx + b.count;
      double* sz = b.sz + b.count;
      for (int q = 0; q < Grid::kFirst; ++q) sx[q] = ref.shift_x;
      for (int q = 0; q < Grid::kFirst; ++q) sz[q] = ref.shift_z;
      b.count += count;
    } else {
      for (int j : grid_.members(ref.cell)) {
        if (b.count == kFilterChunk) finish();
        const int n = b.count++;
        b.id[n] = j, b.sx[n] = ref.shift_x, b.sz[n] = ref.shift_z;
      }
    }
  }
  if (b.count) finish();
}

// 2D cells of a neighbourhood (two or more columns), by the grid's layout.
[[gnu::always_inline]] inline void Engine::scan_cells(int i, const CellRef* cells, int cell_count, const Kinematics& k,
                                                      double now, Event& best) const {
  if (grid_.shape().nx == 2)
    scan_two_columns(i, cells, cell_count, k, now, best);
  else if (grid_.mirrored())
    scan_mirrored_cells(i, cells, cell_count, k, now, best);
  else
    scan_gathered_cells(i, cells, cell_count, k, now, best);
}

// Used for full-width rows lo..hi (one column under a piston, the research's 70-d column: a
// cell is a row, no wraps, no shifts): every partner through all its periodic images
// (disk_disk_time_periodic_x), filtered straight from the rows' mirrored states. The usual
// case puts the rows' survivors side by side in one mask, visited in row and member order (a
// loop per row mispredicted its exit once per row); rows of more disks go in chunks of 64.
// Apart from the 2D scans, whose bookkeeping (cell references, wraps, shifts) this scene
// does not need.
[[gnu::always_inline]] inline void Engine::scan_rows(int i, int lo, int hi, const Kinematics& k, double now,
                                                     Event& best) const {
  const ScanOrigin o{k.x, k.z, k.vx, k.vz, now, g_, scene_.diameter, scene_.width};
  PartnerStates rows[3];
  int total = 0;
  for (int r = lo; r <= hi; ++r) {
    rows[r - lo] = grid_.states(r);
    total += rows[r - lo].count;
  }
  const int n = hi - lo + 1;
  if (total <= kFilterChunk) {
    // One filter call for a prediction's rows (each call costs ~40 instructions of its own);
    // a crossing's single row goes straight to the one-row filter, so that the loop over
    // rows inside keeps a predictable trip count.
    int first[3] = {0, kFilterChunk, kFilterChunk};  // bit of each row's first member
    std::uint64_t survivors = 0;
    if (n == 1) {
      survivors = periodic_x_candidates(o, rows[0]);
    } else {
      survivors = periodic_x_candidates_rows(o, rows, n, first);
    }
    for (; survivors; survivors &= survivors - 1) {
      const int bit = __builtin_ctzll(survivors);
      const int r = (bit >= first[1]) + (bit >= first[2]);
      try_partner<true>(i, grid_.members(lo + r)[bit - first[r]], 0, 0, k, now, best);
    }
    return;
  }
  for (int r = 0; r < n; ++r) {
    const PartnerStates& all = rows[r];
    const Grid::Members members = grid_.members(lo + r);
    for (int start = 0; start < all.count; start += kFilterChunk) {
      const PartnerStates part = all.slice(start, std::min(kFilterChunk, all.count - start));
      std::uint64_t survivors = periodic_x_candidates(o, part);
      for (; survivors; survivors &= survivors - 1)
        try_partner<true>(i, members[start + __builtin_ctzll(survivors)], 0, 0, k, now, best);
    }
  }
}

Engine::Kinematics Engine::kinematics(int i, double now) const {
  Kinematics k;
  motion_at(i, now, k.x, k.z, k.vx, k.vz);
  return k;
}

// Keeps the disk's best pair event (`pair`, time from now) and puts the earlier of it and its
// boundary event into its queue slot. Inlined into its four callers: a call had cost the
// default scene 1% of its instructions (passing the event by value).
[[gnu::always_inline]] inline void Engine::schedule(int i, Event pair, const Kinematics& k, double now) {
  pair.time += now;
  best_pair_[i] = pair;
  Event e = boundary_events(i, k, now);
  e.time += now;
  if (best_pair_[i].time < e.time) e = best_pair_[i];
  events_[i] = e;
  set_slot_time(i, e.time);
}

void Engine::predict(int i, double now) {
  const Kinematics k = kinematics(i, now);
  const int c = grid_.cell_of(i);
  const GridShape& gs = grid_.shape();
  if (gs.nx == 1) {  // full-width rows: a cell is a row
    Event pair = no_event();
    scan_rows(i, std::max(c - 1, 0), std::min(c + 1, gs.nz - 1), k, now, pair);
    schedule(i, pair, k, now);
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
  scan_cells(i, cells, count, k, now, pair);
  schedule(i, pair, k, now);
}

// After a crossing the disk keeps its best pair event found so far (if its partner has not
// collided since) and scans only the cells that just came into its neighbourhood.
void Engine::predict_after_crossing(int i, int side, double now) {
  const GridShape& gs = grid_.shape();
  const bool x_side = side == side_right || side == side_left;
  Event pair = best_pair_[i];
  if ((x_side && gs.nx < 3) || (pair.kind == EventKind::disk_disk && disk_[pair.partner].count != pair.partner_count)) {
    predict(i, now);
    return;
  }
  pair.time -= now;  // the scans work in times from now
  const Kinematics k = kinematics(i, now);
  const int c = grid_.cell_of(i);
  if (gs.nx == 1) {  // full-width rows (a cell is a row): only row crossings
    const int new_row = c + (side == side_up ? 1 : -1);
    if (new_row >= 0 && new_row < gs.nz) scan_rows(i, new_row, new_row, k, now, pair);
    schedule(i, pair, k, now);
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
  scan_cells(i, cells, count, k, now, pair);
  schedule(i, pair, k, now);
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
      if (t < e.time) {
        e.time = t;
        e.kind = EventKind::piston_row;
        e.side = side_up;
      }
    }
    if (piston_row_ > 0) {
      const double t = fall_to_level_time(reach - grid_.z_lo(piston_row_), v, g_);
      if (t < e.time) {
        e.time = t;
        e.kind = EventKind::piston_row;
        e.side = side_down;
      }
    }
    e.time += now_;
  }
  events_[scene_.n] = e;
  set_slot_time(scene_.n, e.time);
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
    set_slot_time(i, t);
  }
}

void Engine::reset_predictions() {
  for (int i = 0; i < scene_.n; ++i) predict(i);
  predict_piston_row();
  rebuild_calendars();  // bucket width for the events now at hand (times moved in a rebase)
}

}  // namespace vp

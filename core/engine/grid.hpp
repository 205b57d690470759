// The cell grid: nx periodic columns times nz rows, cells at least one diameter wide so a
// disk can only touch disks of its own and the eight neighbouring cells. Under a piston the
// rows are not periodic and the top row is open-ended (it reaches any height), so the grid
// stays correct whatever the piston does; the engine rebuilds it when the piston's range
// moves (see Engine::rebase). In the periodic bulk box the rows are periodic too.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "core/engine/pair_scan.hpp"

namespace vp {

struct GridShape {
  int nx = 3;             // columns (1 or more; with fewer than 3, pairs are tried through 3 images)
  int nz = 1;             // rows
  double cell_width = 1;  // W / nx
  double row_height = 1;  // height of every row but an open-ended top row (nominal if row_lo is given)
  bool periodic_z = false;
  double period_z = 0;  // periodic box height (periodic_z only)
  // Rows of unequal heights (under a piston only): the lower edge of each row, row_lo[0] = 0,
  // increasing by at least a diameter. Empty: rows of row_height.
  std::vector<double> row_lo;
};

class Grid {
 public:
  void build(const GridShape& shape, int disks);
  // Cells under a piston (full-width rows, and 2D cells of many disks in wide columns) keep
  // their members' states as arrays too (see set_state): the filters then read a cell's
  // partners in sequence. The bulk box's small cells (about one disk each) are cheaper
  // without: a scan gathers their members from the engine.
  bool mirrored() const { return !shape_.periodic_z; }
  const GridShape& shape() const { return shape_; }
  int cells() const { return shape_.nx * shape_.nz; }
  int column_of(double x) const;
  int row_of(double z) const;
  int cell(int column, int row) const { return row * shape_.nx + column; }
  int column(int cell) const { return cell % shape_.nx; }
  int row(int cell) const { return cell / shape_.nx; }
  double x_lo(int column) const { return column * shape_.cell_width; }
  double x_hi(int column) const { return (column + 1) * shape_.cell_width; }
  double z_lo(int row) const { return edge_[row]; }
  double z_hi(int row) const { return edge_[row + 1]; }  // infinite for an open-ended top row
  double min_row_height() const;
  void insert(int disk, int cell);
  void move(int disk, int cell);
  // Undoes move(disk, ...) exactly: the disk back into `cell` at member slot `slot` (its
  // slot_of() before the move), the member that had taken that slot back at the end, where the
  // move had found it; every later change to both cells undone first.
  void move_back(int disk, int cell, int slot);
  // Region by region on threads: cells of different domains change at once. Every list a
  // crowded cell can need is then made ahead (at most disks / (kFirst + 1) cells are crowded,
  // so spill_ never grows while they are read) and handed out under a lock.
  void set_concurrent(bool on);
  // Every disk renamed, disk i becoming new_of_old[i] (the engine's memory order): each keeps
  // its cell and its slot there, so the mirrors stay as they are.
  void renumber(const std::vector<int>& new_of_old);
  // The mirror of a disk's state in its cell's arrays; the engine calls it whenever the state
  // changes (the mirror is derived data: not serialized, rebuilt after a restore).
  void set_state(int disk, double x, double z, double vx, double vz, double t) {
    if (!mirrored()) return;
    Mirror& m = mirror_[cell_of_[disk]];
    const std::size_t k = static_cast<std::size_t>(slot_in_cell_[disk]), s = m.stride;
    double* d = m.data.data();
    d[k] = x;
    d[s + k] = z;
    d[2 * s + k] = vx;
    d[3 * s + k] = vz;
    d[4 * s + k] = t;
  }
  // The members' mirrored states: arrays of stride >= count rounded up to whole vectors.
  PartnerStates states(int cell) const {
    const Mirror& m = mirror_[cell];
    const double* d = m.data.data();
    const std::size_t s = m.stride;
    return {d, d + s, d + 2 * s, d + 3 * s, d + 4 * s, static_cast<int>(m.ids.size())};
  }
  // Asks for a cell's mirrored states to be fetched into the cache ahead of a scan.
  void prefetch_states(int cell) const {
    const Mirror& m = mirror_[cell];
    const double* d = m.data.data();
    const std::size_t s = m.stride, n = m.ids.size();
    if (n == 0) return;
    for (std::size_t a = 0; a < 5; ++a) {
      for (std::size_t k = 0; k < n; k += 8) __builtin_prefetch(d + a * s + k);
      __builtin_prefetch(d + a * s + n - 1);
    }
  }
  // Membership. A mirrored cell (tens of disks) keeps its members' ids beside their states.
  // A cell of the bulk box (about one disk) has a block of 16 bytes (four to a cache line)
  // holding its count and its members side by side while they are at most kFirst (entries past
  // the count are stale); for a cell of more (2% of them), the index of the list in spill_ that
  // then holds all of them in slot order. So nearly all live in their block alone: no vector
  // per cell (24 bytes and an allocation each, and two more cache lines per move), and a
  // 10^6-disk box's blocks take 16 MB, not 32. A scan copies a block's members without a loop
  // over the cell's few members and reads the count from the same line.
  static constexpr int kFirst = 3;
  struct alignas(16) Block {
    int member[kFirst];  // the members while count <= kFirst; else member[0] is the list's index
    int count;
  };
  // A cell's members in slot order (valid until the cell changes).
  struct Members {
    const int* data;
    int count;
    const int* begin() const { return data; }
    const int* end() const { return data + count; }
    std::size_t size() const { return static_cast<std::size_t>(count); }
    int operator[](int k) const { return data[k]; }
  };
  const int* first_members(int cell) const { return blocks_[cell].member; }  // (cells without mirrors)
  int count(int cell) const { return mirrored() ? static_cast<int>(mirror_[cell].ids.size()) : blocks_[cell].count; }
  Members members(int cell) const {
    if (mirrored()) return {mirror_[cell].ids.data(), static_cast<int>(mirror_[cell].ids.size())};
    return {block_members(blocks_[cell]), blocks_[cell].count};
  }
  int cell_of(int disk) const { return cell_of_[disk]; }
  // Prefetches (hints, no effect on results): a disk's entries, and the blocks of a cell's 3x3
  // neighbourhood (away from the edges: those of a wrapped neighbourhood are left to the scan;
  // a mirrored grid has no blocks, its scans prefetch their states themselves).
  void prefetch_disk(int disk) const {
    __builtin_prefetch(&cell_of_[disk]);
    __builtin_prefetch(&slot_in_cell_[disk]);
  }
  void prefetch_neighbourhood(int cell) const {
    const int nx = shape_.nx;
    if (mirrored() || cell < nx + 1 || cell + nx + 1 >= cells()) return;
    for (int oz = -1; oz <= 1; ++oz) {
      __builtin_prefetch(&blocks_[cell + oz * nx - 1]);
      __builtin_prefetch(&blocks_[cell + oz * nx + 1]);
    }
  }
  int slot_of(int disk) const { return slot_in_cell_[disk]; }
  // Shape and membership consistent for `disks` disks in a box of width `width` (checks
  // every index before using it: for state read from a file).
  bool consistent(int disks, double width) const {
    const GridShape& g = shape_;
    if (g.nx < 1 || g.nz < 1 || static_cast<long long>(g.nx) * g.nz > 100000000LL) return false;
    if (!(g.row_height > 0) || !(g.cell_width > 0) || std::abs(g.cell_width * g.nx - width) > 1e-9 * width)
      return false;
    if (!g.row_lo.empty()) {
      if (g.periodic_z || g.row_lo.size() != static_cast<std::size_t>(g.nz) || g.row_lo[0] != 0) return false;
      for (std::size_t r = 1; r < g.row_lo.size(); ++r)
        if (!(g.row_lo[r] > g.row_lo[r - 1]) || !std::isfinite(g.row_lo[r])) return false;
    }
    if ((mirrored() ? mirror_.size() : blocks_.size()) != static_cast<std::size_t>(g.nx) * g.nz ||
        edge_.size() != static_cast<std::size_t>(g.nz) + 1 || cell_of_.size() != static_cast<std::size_t>(disks) ||
        slot_in_cell_.size() != static_cast<std::size_t>(disks))
      return false;
    std::size_t total = 0;
    for (int c = 0; c < cells(); ++c) {
      total += members(c).size();
      for (int j : members(c))
        if (j < 0 || j >= disks) return false;
    }
    if (total != static_cast<std::size_t>(disks)) return false;
    for (int i = 0; i < disks; ++i) {
      const int c = cell_of_[i], k = slot_in_cell_[i];
      if (c < 0 || c >= cells() || k < 0 || k >= count(c) || members(c)[k] != i) return false;
    }
    return true;
  }
  template <class Archive>
  void serialize(Archive& a) {
    a.io(shape_.nx);
    a.io(shape_.nz);
    a.io(shape_.cell_width);
    a.io(shape_.row_height);
    a.io(shape_.periodic_z);
    a.io(shape_.period_z);
    a.io(shape_.row_lo);
    std::vector<std::vector<int>> lists;  // the members, cell by cell (the format's layout)
    if constexpr (!Archive::reading) lists = member_lists();
    a.io(lists);
    a.io(cell_of_);
    a.io(slot_in_cell_);
    if constexpr (Archive::reading) {
      set_members(lists);
      reset_mirror();
      // (only for a shape that matches the members read: a corrupted nz must not size the edges)
      if (shape_.nz > 0 && shape_.nx > 0 &&
          lists.size() == static_cast<std::size_t>(shape_.nx) * static_cast<std::size_t>(shape_.nz) &&
          (shape_.row_lo.empty() || shape_.row_lo.size() == static_cast<std::size_t>(shape_.nz)))
        set_edges();
    }
  }
  std::size_t memory_bytes() const {
    std::size_t b = blocks_.capacity() * sizeof(Block) + 2 * cell_of_.capacity() * sizeof(int) +
                    spill_.capacity() * sizeof(std::vector<int>) + spare_lists_.capacity() * sizeof(int);
    for (const auto& m : spill_) b += m.capacity() * sizeof(int);
    b += mirror_.capacity() * sizeof(Mirror) + (edge_.capacity() + shape_.row_lo.capacity()) * sizeof(double);
    for (const auto& m : mirror_) b += m.data.capacity() * sizeof(double) + m.ids.capacity() * sizeof(int);
    return b;
  }

 private:
  struct Mirror {
    std::vector<double> data;  // 5 arrays of `stride`
    std::size_t stride = 0;
    std::vector<int> ids;  // the members, in slot order
  };
  void reset_mirror();  // the states' arrays sized for the members; states to be set again by the engine
  void set_edges();     // edge_ from the shape
  void grow_mirror(int cell);
  std::vector<std::vector<int>> member_lists() const;
  void set_members(const std::vector<std::vector<int>>& lists);
  // A block's members: in the block, or in its list once they are more than kFirst.
  const int* block_members(const Block& b) const { return b.count <= kFirst ? b.member : spill_[b.member[0]].data(); }
  int* block_members(Block& b) { return const_cast<int*>(std::as_const(*this).block_members(std::as_const(b))); }
  void spill_out(Block& b);  // a member past kFirst comes: the block's members move to a list
  void spill_in(Block& b);   // down to kFirst: back into the block
  GridShape shape_;
  std::vector<double> edge_;  // nz + 1: lower edge of each row, then the top (infinite under a piston)
  std::vector<Block> blocks_;
  std::vector<std::vector<int>> spill_;     // lists of the cells of more than kFirst members
  std::vector<int> spare_lists_;            // lists in spill_ not in use (kept with their capacity)
  std::unique_ptr<std::mutex> spill_lock_;  // (set_concurrent)
  std::vector<Mirror> mirror_;
  std::vector<int> cell_of_;
  std::vector<int> slot_in_cell_;
  void remove(int disk);
};

}  // namespace vp

#include "core/engine/grid.hpp"

#include <algorithm>

namespace vp {

void Grid::build(const GridShape& shape, int disks) {
  shape_ = shape;
  set_edges();
  blocks_.assign(mirrored() ? 0 : cells(), Block{{}, 0});
  spill_.clear();
  spare_lists_.clear();
  cell_of_.assign(disks, -1);
  slot_in_cell_.assign(disks, -1);
  mirror_.assign(mirrored() ? cells() : 0, {});
}

std::vector<std::vector<int>> Grid::member_lists() const {
  std::vector<std::vector<int>> lists(mirrored() ? mirror_.size() : blocks_.size());
  for (std::size_t c = 0; c < lists.size(); ++c) {
    const Members m = members(static_cast<int>(c));
    lists[c].assign(m.begin(), m.end());
  }
  return lists;
}

void Grid::set_members(const std::vector<std::vector<int>>& lists) {
  spill_.clear();
  spare_lists_.clear();
  if (mirrored()) {
    blocks_.clear();
    mirror_.assign(lists.size(), {});
    for (std::size_t c = 0; c < lists.size(); ++c) mirror_[c].ids = lists[c];
    return;
  }
  mirror_.clear();
  blocks_.assign(lists.size(), Block{{}, 0});
  for (std::size_t c = 0; c < lists.size(); ++c) {
    Block& b = blocks_[c];
    b.count = static_cast<int>(lists[c].size());
    if (b.count > kFirst) {
      b.member[0] = static_cast<int>(spill_.size());
      spill_.push_back(lists[c]);
    } else {
      std::copy(lists[c].begin(), lists[c].end(), b.member);
    }
  }
}

void Grid::spill_out(Block& b) {
  std::unique_lock<std::mutex> lock;
  if (spill_lock_) lock = std::unique_lock<std::mutex>(*spill_lock_);
  if (spare_lists_.empty()) {
    spare_lists_.push_back(static_cast<int>(spill_.size()));
    spill_.emplace_back();
  }
  const int list = spare_lists_.back();
  spare_lists_.pop_back();
  spill_[list].assign(b.member, b.member + kFirst);
  b.member[0] = list;
}

void Grid::spill_in(Block& b) {
  const int index = b.member[0];
  std::vector<int>& list = spill_[index];
  std::copy(list.begin(), list.begin() + kFirst, b.member);
  list.clear();
  std::unique_lock<std::mutex> lock;
  if (spill_lock_) lock = std::unique_lock<std::mutex>(*spill_lock_);
  spare_lists_.push_back(index);
}

void Grid::reset_mirror() {
  for (Mirror& m : mirror_) {
    m.stride = static_cast<std::size_t>(PartnerStates::padded(static_cast<int>(m.ids.size())));
    m.data.assign(5 * m.stride, 0.0);
  }
}

// Room for one more member: twice the lanes, in whole vectors.
void Grid::grow_mirror(int cell) {
  Mirror& m = mirror_[cell];
  const std::size_t count = m.ids.size();
  const std::size_t stride = static_cast<std::size_t>(PartnerStates::padded(std::max(1, 2 * static_cast<int>(count))));
  std::vector<double> data(5 * stride, 0.0);
  for (int a = 0; a < 5; ++a)
    std::copy(m.data.begin() + a * m.stride, m.data.begin() + a * m.stride + count, data.begin() + a * stride);
  m.data.swap(data);
  m.stride = stride;
}

int Grid::column_of(double x) const {
  const int c = static_cast<int>(std::floor(x / shape_.cell_width));
  return std::clamp(c, 0, shape_.nx - 1);
}

void Grid::set_edges() {
  const int nz = shape_.nz;
  edge_.resize(static_cast<std::size_t>(nz) + 1);
  for (int r = 0; r < nz; ++r) edge_[r] = shape_.row_lo.empty() ? r * shape_.row_height : shape_.row_lo[r];
  edge_[nz] = shape_.periodic_z ? nz * shape_.row_height : std::numeric_limits<double>::infinity();
}

double Grid::min_row_height() const {
  double least = std::numeric_limits<double>::infinity();
  for (int r = 0; r + 1 < shape_.nz; ++r) least = std::min(least, edge_[r + 1] - edge_[r]);
  return least;
}

int Grid::row_of(double z) const {
  if (!shape_.row_lo.empty()) {  // the last row whose lower edge is at or below z
    const auto first = edge_.begin() + 1, last = edge_.begin() + shape_.nz;
    return static_cast<int>(std::upper_bound(first, last, z) - first);
  }
  const double r = std::floor(z / shape_.row_height);
  if (!(r < shape_.nz - 1)) return shape_.nz - 1;
  return r < 0 ? 0 : static_cast<int>(r);
}

void Grid::insert(int disk, int cell) {
  cell_of_[disk] = cell;
  if (mirrored()) {
    Mirror& m = mirror_[cell];
    if (m.ids.size() + 1 > m.stride) grow_mirror(cell);
    slot_in_cell_[disk] = static_cast<int>(m.ids.size());
    m.ids.push_back(disk);
    return;
  }
  Block& b = blocks_[cell];
  const int slot = b.count;
  slot_in_cell_[disk] = slot;
  if (slot < kFirst) {
    b.member[slot] = disk;
  } else {
    if (slot == kFirst) spill_out(b);
    spill_[b.member[0]].push_back(disk);
  }
  b.count = slot + 1;
}

// The last member takes the leaving one's slot (and, in a mirror, its states' lanes).
void Grid::remove(int disk) {
  const int cell = cell_of_[disk];
  const int slot = slot_in_cell_[disk];
  if (mirrored()) {
    Mirror& m = mirror_[cell];
    const std::size_t from = m.ids.size() - 1;
    const int last = m.ids[from];
    m.ids[slot] = last;
    slot_in_cell_[last] = slot;
    for (std::size_t a = 0; a < 5; ++a) m.data[a * m.stride + slot] = m.data[a * m.stride + from];
    m.ids.pop_back();
    return;
  }
  Block& b = blocks_[cell];
  int* list = block_members(b);
  const int from = b.count - 1;
  const int last = list[from];
  list[slot] = last;
  slot_in_cell_[last] = slot;
  if (from >= kFirst) {  // the members were in a list
    spill_[b.member[0]].pop_back();
    if (from == kFirst) spill_in(b);
  }
  b.count = from;
}

void Grid::renumber(const std::vector<int>& new_of_old) {
  for (Block& b : blocks_) {
    int* list = block_members(b);
    for (int k = 0; k < b.count; ++k) list[k] = new_of_old[list[k]];
  }
  for (Mirror& m : mirror_)
    for (int& disk : m.ids) disk = new_of_old[disk];
  std::vector<int> cell_of(cell_of_.size()), slot(slot_in_cell_.size());
  for (std::size_t old = 0; old < cell_of_.size(); ++old) {
    cell_of[new_of_old[old]] = cell_of_[old];
    slot[new_of_old[old]] = slot_in_cell_[old];
  }
  cell_of_.swap(cell_of);
  slot_in_cell_.swap(slot);
}

void Grid::move(int disk, int cell) {
  remove(disk);
  insert(disk, cell);
}

void Grid::move_back(int disk, int cell, int slot) {
  remove(disk);
  insert(disk, cell);
  const int end = slot_in_cell_[disk];
  if (end == slot) return;
  // The member at `slot` came from the end when the disk left: the two trade places again.
  if (mirrored()) {
    Mirror& m = mirror_[cell];
    const int other = m.ids[static_cast<std::size_t>(slot)];
    std::swap(m.ids[static_cast<std::size_t>(slot)], m.ids[static_cast<std::size_t>(end)]);
    for (std::size_t a = 0; a < 5; ++a) std::swap(m.data[a * m.stride + slot], m.data[a * m.stride + end]);
    slot_in_cell_[other] = end;
  } else {
    int* list = block_members(blocks_[cell]);
    const int other = list[slot];
    std::swap(list[slot], list[end]);
    slot_in_cell_[other] = end;
  }
  slot_in_cell_[disk] = slot;
}

void Grid::set_concurrent(bool on) {
  if (!on) {
    spill_lock_.reset();
    return;
  }
  const std::size_t crowded_most = cell_of_.size() / (kFirst + 1) + 1;
  spill_.reserve(crowded_most);
  while (spill_.size() < crowded_most) {
    spare_lists_.push_back(static_cast<int>(spill_.size()));
    spill_.emplace_back();
  }
  if (!spill_lock_) spill_lock_ = std::make_unique<std::mutex>();
}

}  // namespace vp

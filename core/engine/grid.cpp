#include "core/engine/grid.hpp"

#include <algorithm>

namespace vp {

void Grid::build(const GridShape& shape, int disks) {
  shape_ = shape;
  set_edges();
  members_.assign(cells(), {});
  cell_of_.assign(disks, -1);
  slot_in_cell_.assign(disks, -1);
  mirror_.assign(mirrored() ? cells() : 0, {});
  first_.assign(mirrored() ? 0 : static_cast<std::size_t>(cells()) * kFirstStride, 0);
}

void Grid::reset_first() {
  first_.assign(mirrored() ? 0 : members_.size() * kFirstStride, 0);
  for (std::size_t c = 0; c < members_.size() && !mirrored(); ++c) {
    for (std::size_t k = 0; k < members_[c].size() && k < static_cast<std::size_t>(kFirst); ++k)
      first_[c * kFirstStride + k] = members_[c][k];
    first_[c * kFirstStride + kCountSlot] = static_cast<int>(members_[c].size());
  }
}

void Grid::reset_mirror() {
  mirror_.assign(mirrored() ? members_.size() : 0, {});
  for (std::size_t c = 0; c < mirror_.size(); ++c) {
    Mirror& m = mirror_[c];
    m.stride = static_cast<std::size_t>(PartnerStates::padded(static_cast<int>(members_[c].size())));
    m.data.assign(5 * m.stride, 0.0);
  }
}

// Room for one more member: twice the lanes, in whole vectors.
void Grid::grow_mirror(int cell) {
  Mirror& m = mirror_[cell];
  const std::size_t stride =
      static_cast<std::size_t>(PartnerStates::padded(std::max(1, 2 * static_cast<int>(members_[cell].size()))));
  std::vector<double> data(5 * stride, 0.0);
  for (int a = 0; a < 5; ++a)
    std::copy(m.data.begin() + a * m.stride, m.data.begin() + a * m.stride + members_[cell].size(),
              data.begin() + a * stride);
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
  if (mirrored() && members_[cell].size() + 1 > mirror_[cell].stride) grow_mirror(cell);
  cell_of_[disk] = cell;
  const int slot = static_cast<int>(members_[cell].size());
  slot_in_cell_[disk] = slot;
  members_[cell].push_back(disk);
  set_first(cell, slot, disk, slot + 1);
}

void Grid::remove(int disk) {
  const int cell = cell_of_[disk];
  auto& list = members_[cell];
  const int slot = slot_in_cell_[disk];
  const int last = list.back();
  list[slot] = last;
  slot_in_cell_[last] = slot;
  set_first(cell, slot, last, static_cast<int>(list.size()) - 1);
  if (mirrored()) {
    Mirror& m = mirror_[cell];
    const std::size_t from = list.size() - 1;
    for (int a = 0; a < 5; ++a) m.data[a * m.stride + slot] = m.data[a * m.stride + from];
  }
  list.pop_back();
}

void Grid::renumber(const std::vector<int>& new_of_old) {
  for (auto& list : members_)
    for (int& disk : list) disk = new_of_old[disk];
  std::vector<int> cell_of(cell_of_.size()), slot(slot_in_cell_.size());
  for (std::size_t old = 0; old < cell_of_.size(); ++old) {
    cell_of[new_of_old[old]] = cell_of_[old];
    slot[new_of_old[old]] = slot_in_cell_[old];
  }
  cell_of_.swap(cell_of);
  slot_in_cell_.swap(slot);
  reset_first();
}

void Grid::move(int disk, int cell) {
  remove(disk);
  insert(disk, cell);
}

}  // namespace vp

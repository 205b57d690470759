#include "core/grid.hpp"

#include <algorithm>

namespace vp {

void Grid::build(const GridShape& shape, int disks) {
  shape_ = shape;
  members_.assign(cells(), {});
  cell_of_.assign(disks, -1);
  slot_in_cell_.assign(disks, -1);
}

int Grid::column_of(double x) const {
  const int c = static_cast<int>(std::floor(x / shape_.cell_width));
  return std::clamp(c, 0, shape_.nx - 1);
}

int Grid::row_of(double z) const {
  const double r = std::floor(z / shape_.row_height);
  if (!(r < shape_.nz - 1)) return shape_.nz - 1;
  return r < 0 ? 0 : static_cast<int>(r);
}

void Grid::insert(int disk, int cell) {
  cell_of_[disk] = cell;
  slot_in_cell_[disk] = static_cast<int>(members_[cell].size());
  members_[cell].push_back(disk);
}

void Grid::remove(int disk) {
  auto& list = members_[cell_of_[disk]];
  const int slot = slot_in_cell_[disk];
  const int last = list.back();
  list[slot] = last;
  slot_in_cell_[last] = slot;
  list.pop_back();
}

void Grid::move(int disk, int cell) {
  remove(disk);
  insert(disk, cell);
}

}  // namespace vp

// The order in which the engine lays the disks out in memory: cell by cell along a curve that
// keeps neighbouring cells near each other in the order, so a disk's neighbours (the partners
// a prediction reads) sit in the cache lines next to its own.
#pragma once

#include <vector>

namespace vp {

// The cells (index row * nx + column) of an nx x nz grid in curve order: with one column, the
// rows bottom to top; otherwise along a Hilbert curve over the smallest power-of-two square
// that covers the grid (cells outside it skipped), whose consecutive cells are side by side.
std::vector<int> cells_in_curve_order(int nx, int nz);

}  // namespace vp

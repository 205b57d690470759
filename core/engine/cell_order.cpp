#include "core/engine/cell_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace vp {

namespace {

// The position of (x, y) along the Hilbert curve over a side x side square (side a power of
// two): quadrant by quadrant from the largest, each rotated so the curve enters and leaves
// it next to its neighbours.
std::uint64_t hilbert_index(std::uint64_t side, std::uint64_t x, std::uint64_t y) {
  std::uint64_t d = 0;
  for (std::uint64_t s = side / 2; s > 0; s /= 2) {
    const std::uint64_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = side - 1 - x;
        y = side - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

std::vector<int> cells_in_curve_order(int nx, int nz) {
  std::vector<int> order(static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz));
  std::iota(order.begin(), order.end(), 0);
  if (nx <= 1) return order;
  std::uint64_t side = 1;
  while (side < static_cast<std::uint64_t>(std::max(nx, nz))) side *= 2;
  std::vector<std::uint64_t> key(order.size());
  for (std::size_t c = 0; c < order.size(); ++c)
    key[c] = hilbert_index(side, c % static_cast<std::size_t>(nx), c / static_cast<std::size_t>(nx));
  std::sort(order.begin(), order.end(), [&key](int a, int b) { return key[a] < key[b]; });
  return order;
}

}  // namespace vp

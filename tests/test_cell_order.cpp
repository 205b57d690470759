// The cells' curve order: a permutation of the cells, consecutive cells side by side.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "core/engine/cell_order.hpp"

using namespace vp;

namespace {

bool is_permutation_of_cells(std::vector<int> order, int cells) {
  std::sort(order.begin(), order.end());
  std::vector<int> all(static_cast<std::size_t>(cells));
  std::iota(all.begin(), all.end(), 0);
  return order == all;
}

// Steps along the order between cells that are not side by side (a Hilbert curve has none
// over a power-of-two square).
int jumps(const std::vector<int>& order, int nx) {
  int count = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int dx = std::abs(order[k] % nx - order[k - 1] % nx), dz = std::abs(order[k] / nx - order[k - 1] / nx);
    count += dx + dz != 1;
  }
  return count;
}

}  // namespace

TEST_CASE("cell order: a Hilbert curve over a power-of-two square steps to a side neighbour every time",
          "[cell_order]") {
  for (int side : {2, 4, 8, 64}) {
    const std::vector<int> order = cells_in_curve_order(side, side);
    REQUIRE(is_permutation_of_cells(order, side * side));
    CHECK(order.front() == 0);
    CHECK(jumps(order, side) == 0);
  }
}

TEST_CASE("cell order: other shapes are permutations with few jumps, one column is its rows", "[cell_order]") {
  for (auto [nx, nz] : {std::pair{5, 13}, std::pair{100, 3}, std::pair{3, 1000}, std::pair{1000, 1000}}) {
    INFO(nx << " x " << nz);
    const std::vector<int> order = cells_in_curve_order(nx, nz);
    REQUIRE(is_permutation_of_cells(order, nx * nz));
    CHECK(jumps(order, nx) < nx * nz / 4);
  }
  const std::vector<int> rows = cells_in_curve_order(1, 7);
  CHECK(rows == std::vector<int>{0, 1, 2, 3, 4, 5, 6});
}

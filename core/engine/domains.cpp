#include "core/engine/domains.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vp {

namespace {

// Range k of `parts` equal ranges of `count` indices: its first index.
int range_start(int count, int parts, int k) {
  return static_cast<int>(static_cast<long long>(count) * k / parts);
}

// Per index along one direction of `count` cells cut into `parts` ranges: the range and the
// cells between the index and the nearest index of another range (periodic), capped.
void cut(int count, int parts, std::vector<int>& range, std::vector<int>& depth) {
  range.assign(static_cast<std::size_t>(count), 0);
  depth.assign(static_cast<std::size_t>(count), 255);
  if (parts == 1) return;
  for (int k = 0; k < parts; ++k) {
    const int lo = range_start(count, parts, k), hi = range_start(count, parts, k + 1);  // [lo, hi)
    for (int c = lo; c < hi; ++c) {
      range[static_cast<std::size_t>(c)] = k;
      depth[static_cast<std::size_t>(c)] = std::min({c - lo, hi - 1 - c, 255});
    }
  }
}

void check_cut(const char* key, int parts, int count) {
  if (parts < 1 || parts > 256 || (parts > 1 && count / parts < DomainMap::kMinCells))
    throw std::invalid_argument(std::string(key) + " = " + std::to_string(parts) + ": allowed 1 to " +
                                std::to_string(std::max(1, std::min(256, count / DomainMap::kMinCells))) +
                                " for a grid of " + std::to_string(count) + " cells across (at least " +
                                std::to_string(DomainMap::kMinCells) + " cells per domain)");
}

}  // namespace

DomainMap::DomainMap(int columns, int rows, int domains_x, int domains_z)
    : domains_x_(domains_x), domains_z_(domains_z) {
  check_cut("domains_x", domains_x, columns);
  check_cut("domains_z", domains_z, rows);
  std::vector<int> range_x, depth_x, range_z, depth_z;
  cut(columns, domains_x, range_x, depth_x);
  cut(rows, domains_z, range_z, depth_z);
  const std::size_t cells = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  domain_.resize(cells);
  depth_.resize(cells);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      const std::size_t c = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) + col;
      domain_[c] = static_cast<std::uint16_t>(range_z[row] * domains_x + range_x[col]);
      depth_[c] = static_cast<std::uint8_t>(std::min(depth_x[col], depth_z[row]));
    }
  // The cell across each side (right, left, up, down: periodic both ways).
  flags_.assign(cells, 0);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      const auto at = [&](int x, int z) {
        return static_cast<std::size_t>((z + rows) % rows) * static_cast<std::size_t>(columns) +
               (x + columns) % columns;
      };
      const std::size_t c = at(col, row),
                        across[4] = {at(col + 1, row), at(col - 1, row), at(col, row + 1), at(col, row - 1)};
      int f = depth_[c] >= kPrivateDepth ? kPrivate : 0;
      for (int side = 0; side < 4; ++side)
        if (depth_[across[side]] >= kPrivateDepth) f |= kPrivateAcross << side;
      flags_[c] = static_cast<std::uint8_t>(f);
    }
}

}  // namespace vp

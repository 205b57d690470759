// The cell grid: rows of one height and rows of unequal heights agree on which row holds a
// height, their edges, and what a consistent shape is.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/engine/engine.hpp"
#include "core/engine/grid.hpp"

using namespace vp;

namespace {

// Full-width rows in a column 10 wide under a piston.
GridShape rows(int nz, double row_height, std::vector<double> row_lo = {}) {
  GridShape shape;
  shape.nx = 1;
  shape.nz = nz;
  shape.cell_width = 10;
  shape.row_height = row_height;
  shape.row_lo = std::move(row_lo);
  return shape;
}

}  // namespace

TEST_CASE("grid: rows of unequal heights", "[grid]") {
  GridShape shape = rows(4, 2, {0, 1.5, 4, 4.5});
  Grid g;
  g.build(shape, 3);
  CHECK(g.z_lo(1) == 1.5);
  CHECK(g.z_hi(1) == 4);
  CHECK(g.z_hi(3) == std::numeric_limits<double>::infinity());  // open-ended top row
  CHECK(g.min_row_height() == 0.5);
  CHECK(g.row_of(-1) == 0);
  CHECK(g.row_of(0) == 0);
  CHECK(g.row_of(1.4999) == 0);
  CHECK(g.row_of(1.5) == 1);  // an edge belongs to the row above it, as with floor()
  CHECK(g.row_of(4.2) == 2);
  CHECK(g.row_of(1e300) == 3);
  for (int d = 0; d < 3; ++d) g.insert(d, g.cell(0, g.row_of(1.0 + 1.5 * d)));
  CHECK(g.consistent(3, 10));
  shape.row_lo = {0, 1.5, 1.5, 4.5};  // a row of no height
  Grid bad;
  bad.build(shape, 3);
  for (int d = 0; d < 3; ++d) bad.insert(d, 0);
  CHECK_FALSE(bad.consistent(3, 10));
}

TEST_CASE("grid: rows of one height match floor(z / h)", "[grid]") {
  Grid g;
  g.build(rows(5, 1.75), 1);
  for (double z : {0.0, 1.7499, 1.75, 3.6, 6.9, 7.0, 8.75, 1e9}) {
    const int expected = std::min(4, static_cast<int>(std::floor(z / 1.75)));
    CHECK(g.row_of(z) == expected);
  }
  CHECK(g.z_lo(3) == 3 * 1.75);
  CHECK(g.z_hi(2) == 3 * 1.75);
}

TEST_CASE("grid: under a piston, full-width rows hold about equal counts", "[grid][engine]") {
  SceneParams s;  // the default scene: dilute, its density varies along the column
  Engine e(s, 0);
  e.advance_collisions_per_particle(300);  // the grid has been rebuilt from a spread-out gas
  const Grid& g = e.grid();
  REQUIRE(g.shape().nx == 1);
  REQUIRE_FALSE(g.shape().row_lo.empty());
  CHECK(g.min_row_height() >= s.diameter);
  CHECK(g.z_lo(g.shape().nz - 1) >= e.piston_height_at(e.now()));  // rows reach above the piston
  // The rows holding gas hold about the same number of disks: with rows of one height the
  // counts would follow the density profile (several times more in the middle than at the top).
  int rows = 0;
  double sum = 0, sum2 = 0;
  for (int r = 0; r < g.shape().nz; ++r) {
    const double m = static_cast<double>(g.members(r).size());
    if (g.z_lo(r) > e.piston_height_at(e.now()) * 0.8) break;  // below the thin top of the gas
    ++rows;
    sum += m;
    sum2 += m * m;
  }
  REQUIRE(rows > 10);
  const double mean = sum / rows, spread = std::sqrt(sum2 / rows - mean * mean);
  INFO("rows " << rows << " mean " << mean << " spread " << spread);
  CHECK(mean > 5);
  CHECK(mean < 12);
  CHECK(spread < 0.6 * mean);  // Poisson-like scatter only (sqrt(8) / 8 = 0.35)
}

TEST_CASE("grid: under a piston, a wide dilute column's 2D cells have rows of equal counts", "[grid][engine]") {
  // 4000 disks across 2000 d, their heights falling off as exp(-z / 1200 d): dilute enough (a
  // free path of hundreds of diameters) for the grid's wide, dilute 2D cells.
  SceneParams s;
  s.n = 4000;
  s.width = 2000;
  const double scale = 1200;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<DiskState> disks;
  while (static_cast<int>(disks.size()) < s.n) {
    const double x = s.width * unit(rng), z = 0.5 + 1e-9 - scale * std::log(1 - unit(rng));
    const bool overlaps = std::any_of(disks.begin(), disks.end(), [&](const DiskState& d) {
      const double dx = std::remainder(d.x - x, s.width), dz = d.z - z;
      return dx * dx + dz * dz < 1.0;
    });
    if (!overlaps) disks.push_back({x, z, unit(rng) - 0.5, unit(rng) - 0.5, 0});
  }
  double top = 0;
  for (const DiskState& d : disks) top = std::max(top, d.z);
  Engine e(s, disks, PistonState{top + 1, 0, 0}, 0);
  const Grid& g = e.grid();
  REQUIRE(g.shape().nx >= 3);  // 2D cells
  REQUIRE_FALSE(g.shape().row_lo.empty());
  // The rows holding most of the gas (below 3 scale heights) hold about the same number of
  // disks, so their heights follow the density: thin at the bottom, e^2 times taller at 2
  // scale heights (rows of one height would hold counts falling off as the density).
  std::vector<int> counts;
  for (int r = 0; r < g.shape().nz && g.z_hi(r) < 3 * scale; ++r) {
    int m = 0;
    for (int c = 0; c < g.shape().nx; ++c) m += g.count(g.cell(c, r));
    counts.push_back(m);
  }
  REQUIRE(counts.size() > 10);
  double sum = 0, sum2 = 0;
  for (int m : counts) sum += m, sum2 += static_cast<double>(m) * m;
  const double mean = sum / counts.size(), spread = std::sqrt(sum2 / counts.size() - mean * mean);
  const int high = g.row_of(2 * scale);
  const double bottom_height = g.z_hi(0) - g.z_lo(0), high_height = g.z_hi(high) - g.z_lo(high);
  INFO("rows " << counts.size() << " mean " << mean << " spread " << spread << "; heights " << bottom_height
               << " at the bottom, " << high_height << " at 2 scale heights");
  CHECK(spread < 0.5 * mean);              // Poisson-like scatter only
  CHECK(high_height > 4 * bottom_height);  // e^2 = 7.4 for equal counts; 1 for rows of one height
  REQUIRE_NOTHROW(e.validate());
}

// Membership against a plain model (a vector per cell, a removal moving the last member into
// the gap): the cells' blocks, their lists for more than Grid::kFirst members, the moves back
// into the block, a renumbering and a checkpoint's round trip keep the same members in the
// same slots, in both kinds of grid (bulk cells, and mirrored rows under a piston).
TEST_CASE("grid: membership in blocks and lists, as a vector per cell would keep it", "[grid]") {
  for (bool bulk : {true, false}) {
    GridShape shape;
    shape.nx = bulk ? 3 : 1;
    shape.nz = 3;
    shape.cell_width = bulk ? 2 : 6;
    shape.row_height = 2;
    shape.periodic_z = bulk;
    shape.period_z = bulk ? 6 : 0;
    const int disks = 40, cells = shape.nx * shape.nz;
    Grid g;
    g.build(shape, disks);
    std::vector<std::vector<int>> model(static_cast<std::size_t>(cells));
    std::vector<int> cell_of(disks);
    auto same = [&] {
      for (int c = 0; c < cells; ++c) {
        const Grid::Members m = g.members(c);
        if (std::vector<int>(m.begin(), m.end()) != model[c] || g.count(c) != static_cast<int>(model[c].size()))
          return false;
        for (int k = 0; k < g.count(c) && k < Grid::kFirst; ++k)
          if (model[c].size() <= static_cast<std::size_t>(Grid::kFirst) && g.first_members(c)[k] != model[c][k])
            return false;
      }
      return g.consistent(disks, shape.nx * shape.cell_width);
    };
    for (int d = 0; d < disks; ++d) {  // most into cell 0: it goes through every size up to 20 and more
      cell_of[d] = d % 2 ? 0 : d % cells;
      g.insert(d, cell_of[d]);
      model[cell_of[d]].push_back(d);
    }
    REQUIRE(same());
    // Moves that take cells up and down through kFirst members many times, in a fixed order.
    std::uint64_t r = 12345;
    for (int step = 0; step < 4000; ++step) {
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      const int d = static_cast<int>((r >> 33) % disks), to = static_cast<int>((r >> 13) % cells);
      auto& from = model[cell_of[d]];
      const auto slot = std::find(from.begin(), from.end(), d) - from.begin();
      from[slot] = from.back();
      from.pop_back();
      model[to].push_back(d);
      cell_of[d] = to;
      g.move(d, to);
      if (step % 97 == 0) REQUIRE(same());
    }
    REQUIRE(same());
    // Renamed: disk i becomes (i * 7) mod 40 (a permutation), each in its cell and slot.
    std::vector<int> new_of_old(disks);
    for (int d = 0; d < disks; ++d) new_of_old[d] = (d * 7) % disks;
    g.renumber(new_of_old);
    for (auto& list : model)
      for (int& d : list) d = new_of_old[d];
    CHECK(same());
    ArchiveWriter w;
    g.serialize(w);
    Grid back;
    ArchiveReader rd(w.bytes().data(), w.bytes().size());
    back.serialize(rd);
    for (int c = 0; c < cells; ++c) {
      const Grid::Members a = g.members(c), b = back.members(c);
      CHECK(std::vector<int>(a.begin(), a.end()) == std::vector<int>(b.begin(), b.end()));
    }
    CHECK(back.consistent(disks, shape.nx * shape.cell_width));
    ArchiveWriter again;
    back.serialize(again);
    CHECK(again.bytes() == w.bytes());
  }
}

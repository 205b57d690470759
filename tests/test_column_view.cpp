// The whole-column view's height: out at once, down slowly only in the live front ends.
#include <catch2/catch.hpp>
#include <cmath>

#include "render/column_view.hpp"

using namespace vp;
using vp::render::ColumnTop;

TEST_CASE("the column's top zooms out at once and comes down 0.1% a frame when following", "[column_view]") {
  Snapshot s;
  s.piston_z = 100;
  s.L = s.sigma = std::nan("");  // no statistics yet: room above the piston
  ColumnTop top;
  CHECK(top.update(s, false) == Approx(125));
  s.L = 90;
  s.sigma = 5;                                 // with statistics: the mean plus six sigma, or just above the piston
  CHECK(top.update(s, false) == Approx(125));  // never down in a movie
  s.piston_z = 200;
  CHECK(top.update(s, false) == Approx(210));  // out at once: 1.05 Z beyond L + 6 sigma
  s.piston_z = 50;
  s.L = 50;
  s.sigma = 1;
  const double before = top.top();
  CHECK(top.update(s, true) == Approx(0.999 * before));
  for (int k = 0; k < 20000; ++k) top.update(s, true);
  CHECK(top.top() == Approx(56));  // down to what the sunk piston needs
  top.reset();
  CHECK(top.top() == 0);
}

// The tests' elastic periodic box (tests of the memory order and of region by region).
#pragma once

#include <cmath>

#include "core/engine/scene.hpp"

namespace vp {

// An elastic periodic box of n disks at packing fraction phi.
inline SceneParams bulk_box(int n, double phi) {
  SceneParams s;
  s.wall = WallKind::periodic;
  s.alpha = 1;
  s.n = n;
  s.width = s.height = std::sqrt(n * 3.14159 / 4 / phi);
  return s;
}

}  // namespace vp

// The benchmarks' bulk box: n elastic disks in a square periodic box at packing fraction phi
// (every other key the scene's default). One definition for every driver in bench/.
#pragma once

#include <cmath>

#include "core/engine/constants.hpp"
#include "core/engine/scene.hpp"

namespace vp {

inline SceneParams bulk_box_scene(int n, double phi) {
  SceneParams s;
  s.wall = WallKind::periodic;
  s.alpha = 1;
  s.n = n;
  s.width = s.height = std::sqrt(n * kPi / 4 / phi);
  return s;
}

}  // namespace vp

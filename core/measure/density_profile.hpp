// The gas's density profile averaged over frames, one place for every front end (issue 38):
// the live simulation and a movie's panels count the disks at each frame in bins from z = 0,
// kBins of them spanning the piston's height when the average (re)starts (more are added if
// the gas rises above it), and hand the snapshot the average in disks per unit height, with
// the exact profile of equilibrium beside it where the scene is in equilibrium.
#pragma once

#include <vector>

#include "core/engine/scene.hpp"
#include "core/measure/frame.hpp"

namespace vp {

class DensityProfile {
 public:
  static constexpr int kBins = 64;
  // A fresh average whose kBins bins span `height` (the piston's height now).
  void restart(double height);
  void add(double z);  // one disk's height at the frame's time
  void end_frame() { frames_ += 1; }
  bool empty() const { return frames_ == 0; }
  // The snapshot's profile fields: the average so far over `tau` collisions per particle, and
  // in equilibrium (thermal wall, elastic) the exact profile for as many bins; nothing before
  // the first frame.
  void fill(Snapshot& snap, const SceneParams& scene, double tau) const;

 private:
  double bin_ = 1;
  double frames_ = 0;
  std::vector<double> counts_;
  mutable std::vector<double> exact_;  // (computed once per restart and size)
};

}  // namespace vp

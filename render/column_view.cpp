#include "render/column_view.hpp"

#include <algorithm>
#include <cmath>

namespace vp::render {

double ColumnTop::update(const Snapshot& s, bool follow_down) {
  const double wanted = std::isfinite(s.L) && std::isfinite(s.sigma) && s.sigma > 0
                            ? std::max(s.L + 6 * s.sigma, 1.05 * s.piston_z)
                            : 1.25 * s.piston_z;
  if (follow_down) top_ *= 0.999;
  top_ = std::max(top_, wanted);
  return top_;
}

}  // namespace vp::render

// The periodic boundary's two formulas, written once: the nearest image of a separation and a
// coordinate wrapped into its period.
#pragma once

#include <cmath>

namespace vp {

// The separation `d` moved by whole periods to its nearest image. std::round (a libm call)
// only where the image is not this one, the usual case: a round of less than a half is a
// zero, so the values are those of the unconditional formula.
inline double nearest_image(double d, double period) {
  const double q = d / period;
  return std::fabs(q) >= 0.5 ? d - period * std::round(q) : d;
}

// `x` wrapped into [0, period). The engine lets a disk's x run past W until its crossing
// event; readers that show positions wrap them.
inline double wrap_periodic(double x, double period) {
  return x - period * std::floor(x / period);
}

}  // namespace vp

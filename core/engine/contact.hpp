// Contact-time solvers, one free function per pair of bodies. Each returns the time from
// now until contact, or kNever. All use cancellation-free root formulas (see MODEL.md s5):
// gravity cancels in disk-disk and disk-piston relative motion, so those are linear in
// time; only a body against a fixed height needs a quadratic. Inline: they sit in the
// engine's innermost loops.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace vp {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// Disks at relative position (dx, dz) = r_j - r_i and relative velocity (dvx, dvz) = v_j - v_i,
// contact at distance `diameter`. Only approaching pairs collide; an approaching pair found
// overlapped (round-off) collides at once (returns 0).
inline double disk_disk_time(double dx, double dz, double dvx, double dvz, double diameter) {
  const double b = dx * dvx + dz * dvz;  // r . v
  if (b >= 0) return kNever;             // receding or sliding: never scheduled
  const double v2 = dvx * dvx + dvz * dvz;
  const double excess = dx * dx + dz * dz - diameter * diameter;  // r^2 - d^2
  if (excess <= 0) return 0.0;                                    // overlapped by round-off and approaching
  // b^2 - v^2 (r^2 - d^2) by Lagrange's identity: no cancellation between b^2 and v^2 r^2
  // in a slow, nearly head-on approach from far away.
  const double cross = dx * dvz - dz * dvx;
  const double disc = v2 * diameter * diameter - cross * cross;
  if (disc <= 0) return kNever;  // misses (grazing counts as a miss: zero momentum transfer)
  // t = (-b - sqrt(disc)) / v2 written without the subtraction of nearly equal numbers.
  return excess / (-b + std::sqrt(disc));
}

// Disk-disk contact through the periodic images of the partner along x (period `period`,
// >= 3 diameters): the earliest contact over all images, O(1). Along the straight relative
// line, image k sits at (dx + k W, dz); it can be hit only if the line passes within d of it
// (|cross_k| < d |u|) and it lies ahead (b_k < 0). Because W >= 3d, two such images are more
// than d apart along the line, so the one nearest ahead is hit first; its neighbours are
// tried too, to absorb round-off at the ends of the range.
inline double disk_disk_time_periodic_x(double dx, double dz, double ux, double uz, double diameter, double period) {
  const double speed2 = ux * ux + uz * uz;
  if (speed2 == 0) return kNever;
  const double b0 = dx * ux + dz * uz;
  const double cross0 = dx * uz - dz * ux;
  const double d2v2 = diameter * diameter * speed2;
  if (4 * d2v2 < period * period * uz * uz) {
    // Steep relative motion: the images' lines are more than 2d apart across the line, so only
    // the one nearest to it can be hit (the common case, decided without a square root).
    const double centre = -cross0 / (period * uz);
    if (!(std::fabs(centre) < 1e15)) return kNever;  // an image 1e15 periods away: beyond any flight
    const double image = static_cast<double>(static_cast<long long>(centre + std::copysign(0.5, centre)));
    const double cross = cross0 + image * period * uz;
    if (cross * cross >= d2v2) return kNever;
    return disk_disk_time(dx + image * period, dz, ux, uz, diameter);
  }
  const double speed = std::sqrt(speed2);
  constexpr double kMaxImage = 1e9;        // far beyond any flight between two events
  double lo = -kMaxImage, hi = kMaxImage;  // candidate images k in [lo, hi]
  if (uz != 0) {
    // |cross0 + k W uz| < d |u|
    double a = (-diameter * speed - cross0) / (period * uz), c = (diameter * speed - cross0) / (period * uz);
    if (a > c) std::swap(a, c);
    lo = std::max(lo, std::ceil(a));
    hi = std::min(hi, std::floor(c));
  } else if (std::fabs(dz) >= diameter) {
    return kNever;
  }
  // ahead: b0 + k W ux < 0
  double k;
  if (ux > 0) {
    hi = std::min(hi, std::ceil(-b0 / (period * ux)) - 1);
    k = hi;
  } else if (ux < 0) {
    lo = std::max(lo, std::floor(-b0 / (period * ux)) + 1);
    k = lo;
  } else {
    if (b0 >= 0) return kNever;
    k = lo;
  }
  if (lo > hi) return kNever;
  double best = kNever;
  for (double image = k - 1; image <= k + 1; image += 1) {
    const double t = disk_disk_time(dx + image * period, dz, ux, uz, diameter);
    if (t < best) best = t;
  }
  return best;
}

// A body at height `height_above` above a fixed level, vertical speed `vz` (positive up),
// falling with gravity g > 0: time until it comes down to that level. A body slightly below
// (height_above < 0, round-off) is treated as at the level. Right after a bounce
// (height_above ~ 0, vz > 0) this returns the far root 2 vz / g, never ~0.
inline double fall_to_level_time(double height_above, double vz, double g) {
  const double h = height_above > 0 ? height_above : 0.0;
  const double root = std::sqrt(vz * vz + 2 * g * h);
  if (vz > 0) return (vz + root) / g;  // rises first: far root, includes the flight over the apex
  const double denom = root - vz;      // = root + |vz| > 0 unless h == 0 and vz == 0
  return denom > 0 ? 2 * h / denom : 0.0;
}

// Time until a body at `height_below` under a fixed level, rising with vz under gravity g >= 0,
// reaches the level; kNever if its apex stays below.
inline double rise_to_level_time(double height_below, double vz, double g) {
  if (vz <= 0) return kNever;
  const double h = height_below > 0 ? height_below : 0.0;
  if (g == 0) return h / vz;
  const double disc = vz * vz - 2 * g * h;
  if (disc < 0) return kNever;  // apex below the level
  return 2 * h / (vz + std::sqrt(disc));
}

// Disk-piston: `gap` = Z - d/2 - z (>= 0 in a valid state), disk vertical speed vz, piston V.
// Relative motion is linear; contact only if the disk approaches (vz > V).
inline double disk_piston_time(double gap, double vz, double piston_v) {
  const double closing = vz - piston_v;
  if (closing <= 0) return kNever;
  return gap > 0 ? gap / closing : 0.0;
}

// Linear crossing: distance `distance` >= 0 to a boundary, closing speed `speed`.
inline double linear_time(double distance, double speed) {
  if (speed <= 0) return kNever;
  return distance > 0 ? distance / speed : 0.0;
}

}  // namespace vp

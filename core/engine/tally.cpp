#include "core/engine/tally.hpp"

#include <algorithm>
#include <cmath>

namespace vp {

Tally& Tally::operator+=(const Tally& o) {
  time += o.time;
  z1 += o.z1;
  z2 += o.z2;
  z3 += o.z3;
  z4 += o.z4;
  v2 += o.v2;
  zv += o.zv;
  v1 += o.v1;
  zv2 += o.zv2;
  v4 += o.v4;
  wall_momentum += o.wall_momentum;
  wall_energy += o.wall_energy;
  loss_pair += o.loss_pair;
  loss_piston += o.loss_piston;
  virial += o.virial;
  samples += o.samples;
  layer_count += o.layer_count;
  layer_kx += o.layer_kx;
  layer_kz += o.layer_kz;
  kinetic_samples += o.kinetic_samples;
  momentum_samples += o.momentum_samples;
  momentum2_samples += o.momentum2_samples;
  energy_samples += o.energy_samples;
  energy2_samples += o.energy2_samples;
  pair += o.pair;
  wall += o.wall;
  piston += o.piston;
  tc_elastic += o.tc_elastic;
  events += o.events;
  return *this;
}

Tally& Tally::operator-=(const Tally& o) {
  time -= o.time;
  z1 -= o.z1;
  z2 -= o.z2;
  z3 -= o.z3;
  z4 -= o.z4;
  v2 -= o.v2;
  zv -= o.zv;
  v1 -= o.v1;
  zv2 -= o.zv2;
  v4 -= o.v4;
  wall_momentum -= o.wall_momentum;
  wall_energy -= o.wall_energy;
  loss_pair -= o.loss_pair;
  loss_piston -= o.loss_piston;
  virial -= o.virial;
  samples -= o.samples;
  layer_count -= o.layer_count;
  layer_kx -= o.layer_kx;
  layer_kz -= o.layer_kz;
  kinetic_samples -= o.kinetic_samples;
  momentum_samples -= o.momentum_samples;
  momentum2_samples -= o.momentum2_samples;
  energy_samples -= o.energy_samples;
  energy2_samples -= o.energy2_samples;
  pair -= o.pair;
  wall -= o.wall;
  piston -= o.piston;
  tc_elastic -= o.tc_elastic;
  events -= o.events;
  return *this;
}

void DwellHistogram::add(long long bin, double dt) {
  if (time.empty()) {
    first = bin;
    time.push_back(0);
  }
  if (bin < first) {
    time.insert(time.begin(), static_cast<std::size_t>(first - bin), 0.0);
    first = bin;
  }
  const auto k = static_cast<std::size_t>(bin - first);
  if (k >= time.size()) time.resize(k + 1, 0.0);
  time[k] += dt;
}

DwellHistogram& DwellHistogram::operator+=(const DwellHistogram& o) {
  for (std::size_t k = 0; k < o.time.size(); ++k)
    if (o.time[k] != 0) add(o.first + static_cast<long long>(k), o.time[k]);
  return *this;
}

double DwellHistogram::total() const {
  double s = 0;
  for (double t : time) s += t;
  return s;
}

namespace {

// Five-point Gauss-Legendre: exact for polynomials up to degree 9, and (Z - z_ref)^4 on a
// parabola is degree 8, so these time integrals are exact up to round-off.
constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                0.2369268850561891};

// Time at which a monotone piece of the flight, starting at height z0 with velocity v0
// (same sign through the piece), reaches height target: root of z0 + v0 s - g s^2/2 = target
// nearest to 0, written without cancellation.
double time_to_height(double z0, double v0, double g, double target, bool rising) {
  const double dz = target - z0;  // >= 0 when rising, <= 0 when falling
  if (g == 0) return v0 != 0 ? dz / v0 : 0.0;
  const double disc = std::max(0.0, v0 * v0 - 2 * g * dz);
  // s = (v0 -+ sqrt(disc)) / g = 2 dz / (v0 +- sqrt(disc)), the root nearest to 0
  const double denom = v0 + (rising ? std::sqrt(disc) : -std::sqrt(disc));
  return denom != 0 ? 2 * dz / denom : 0.0;
}

void dwell_monotone(DwellHistogram& h, double z0, double v0, double g, double duration) {
  if (duration <= 0) return;
  const double z1 = z0 + v0 * duration - 0.5 * g * duration * duration;
  long long b0 = static_cast<long long>(std::floor(z0 / h.width));
  const long long b1 = static_cast<long long>(std::floor(z1 / h.width));
  double s_prev = 0;
  if (b0 == b1) {
    h.add(b0, duration);
    return;
  }
  const int step = b1 > b0 ? 1 : -1;
  while (b0 != b1) {
    const double edge = (step > 0 ? (b0 + 1) : b0) * h.width;
    double s = std::clamp(time_to_height(z0, v0, g, edge, step > 0), s_prev, duration);
    h.add(b0, s - s_prev);
    s_prev = s;
    b0 += step;
  }
  h.add(b1, duration - s_prev);
}

}  // namespace

void add_piston_flight(Tally& t, DwellHistogram* dwell, double z0, double v0, double g, double duration, double z_ref) {
  if (duration <= 0) return;
  const double half = 0.5 * duration;
  double a1 = 0, a2 = 0, a3 = 0, a4 = 0, av1 = 0, av2 = 0, azv = 0, azv2 = 0, av4 = 0;
  for (int k = 0; k < 5; ++k) {
    const double s = half * (1 + kNodes[k]);
    const double z = (z0 - z_ref) + v0 * s - 0.5 * g * s * s;
    const double v = v0 - g * s;
    const double w = kWeights[k];
    const double zz = z * z;
    a1 += w * z;
    a2 += w * zz;
    a3 += w * zz * z;
    a4 += w * zz * zz;
    const double vv = v * v;
    av1 += w * v;
    av2 += w * vv;
    azv += w * z * v;
    azv2 += w * z * vv;
    av4 += w * vv * vv;
  }
  t.time += duration;
  t.z1 += half * a1;
  t.z2 += half * a2;
  t.z3 += half * a3;
  t.z4 += half * a4;
  t.v2 += half * av2;
  t.zv += half * azv;
  t.v1 += half * av1;
  t.zv2 += half * azv2;
  t.v4 += half * av4;
  if (!dwell) return;
  // Split at the apex so each piece is monotone.
  const double s_apex = g > 0 ? v0 / g : -1;
  if (s_apex > 0 && s_apex < duration) {
    dwell_monotone(*dwell, z0, v0, g, s_apex);
    const double z_apex = z0 + 0.5 * v0 * s_apex;
    dwell_monotone(*dwell, z_apex, 0.0, g, duration - s_apex);
  } else {
    dwell_monotone(*dwell, z0, v0, g, duration);
  }
}

}  // namespace vp

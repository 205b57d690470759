// The observables of MODEL.md (MODEL.md section 2) as functions of a tally: the one place
// each formula is written. The run's estimators, the renderer's snapshots and the viewer's
// live readouts all call these, so a number means the same thing wherever it is shown.
//
// Heights in a Tally are integrated from a reference z_ref (shifted moments: no cancellation);
// the moments of ell = (Z - L)/sigma_Z follow from the shifted central moments.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/engine/scene.hpp"
#include "core/engine/tally.hpp"

namespace vp {

// Time average of an integral over the tally's duration.
inline double time_mean(double integral, const Tally& t) {
  return integral / t.time;
}

// L = <Z>.
inline double piston_mean_height(const Tally& t, double z_ref) {
  return z_ref + time_mean(t.z1, t);
}

// Var Z = <Z^2> - <Z>^2 (from the shifted moments; may round below zero when Z barely moves).
inline double piston_height_variance(const Tally& t) {
  const double m1 = time_mean(t.z1, t);
  return time_mean(t.z2, t) - m1 * m1;
}

// sigma_Z = sqrt(Var Z), zero where the variance rounds below zero.
inline double piston_height_sigma(const Tally& t) {
  return std::sqrt(std::max(0.0, piston_height_variance(t)));
}

// <ell^3> = <(Z - L)^3> / sigma_Z^3.
inline double ell_third_moment(const Tally& t) {
  const double m1 = time_mean(t.z1, t), m2 = time_mean(t.z2, t), m3 = time_mean(t.z3, t);
  const double var = piston_height_variance(t);
  return (m3 - 3 * m1 * m2 + 2 * m1 * m1 * m1) / std::pow(var, 1.5);
}

// <ell^4> = <(Z - L)^4> / sigma_Z^4.
inline double ell_fourth_moment(const Tally& t) {
  const double m1 = time_mean(t.z1, t), m2 = time_mean(t.z2, t), m3 = time_mean(t.z3, t), m4 = time_mean(t.z4, t);
  const double var = piston_height_variance(t);
  return (m4 - 4 * m1 * m3 + 6 * m1 * m1 * m2 - 3 * m1 * m1 * m1 * m1) / (var * var);
}

// T_P = M <V^2>.
inline double piston_temperature(const Tally& t, double piston_mass) {
  return piston_mass * time_mean(t.v2, t);
}

// T_L = <m (vx^2 + vz^2) / 2> over the disks of the layer below the piston, per sample.
inline double layer_temperature(const Tally& t) {
  return 0.5 * (t.layer_kx + t.layer_kz) / t.layer_count;
}

// The periodic box's compressibility factor Z = P A / (N T). P A = K + (1/2t) sum d |delta p|
// (2D virial, K the kinetic energy), and with the total momentum fixed at zero the kinetic
// temperature has 2(N - 1) degrees of freedom: T = K / (N - 1), so
// Z = (N - 1)/N (1 + sum d|dp| / (2 t K)).
inline double compressibility_factor(const Tally& t, int n) {
  const double dof_factor = n > 1 ? (n - 1.0) / n : 1.0;
  const double kinetic = t.kinetic_samples / t.samples;
  return dof_factor * (1 + t.virial / (2 * t.time * kinetic));
}

// The piston's and the layer's statistics of a tally, with one rule for what cannot be
// estimated: NaN (no time measured: all; no spread of Z: the moments of ell; no layer sample:
// T_L). Snapshots, the live simulation and Python read them from here.
struct PistonReadouts {
  double L, sigma, ell3, ell4, T_P, T_L;
};
inline PistonReadouts piston_readouts(const Tally& t, double z_ref, double piston_mass) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PistonReadouts r{nan, nan, nan, nan, nan, nan};
  if (t.time > 0) {
    const bool spread = piston_height_variance(t) > 0;  // the moments of ell need a spread
    r.L = piston_mean_height(t, z_ref);
    r.sigma = piston_height_sigma(t);
    r.ell3 = spread ? ell_third_moment(t) : nan;
    r.ell4 = spread ? ell_fourth_moment(t) : nan;
    r.T_P = piston_temperature(t, piston_mass);
  }
  if (t.layer_count > 0) r.T_L = layer_temperature(t);
  return r;
}

// One disk of a uniform-in-time sample: counted into the T_L layer if its centre lies within
// `layer` below the piston face. kx, kz are m vx^2 and m vz^2.
inline void add_layer_sample(Tally& t, double piston_z, double z, double kx, double kz, double layer) {
  if (piston_z - z <= layer) {
    t.layer_count += 1;
    t.layer_kx += kx;
    t.layer_kz += kz;
  }
}

// The total weight the wall carries in a steady state, (N m + M) g0.
inline double total_weight(const SceneParams& s) {
  return (s.n * s.mass + s.piston_mass()) * s.gravity;
}

// A balance ratio's standard error (wall force / weight, power in / dissipated): over a
// trajectory the wall's momentum minus weight x time is exactly the change of the total
// vertical momentum P (energy: input minus dissipation = change of E), so the ratio's
// deviation from 1 is a boundary term sum_k (X_end - X_start) / total over `trajectories`,
// each of variance 2 Var(X) (ends far apart in time), Var(X) from `samples` samples of X
// (sums `sum`, `sum2`). Blocks would treat the telescoping pieces as independent and
// overstate the error about 5-fold. NaN without samples.
inline double balance_error(double samples, double sum, double sum2, double total, int trajectories) {
  if (!(samples > 0) || total == 0 || trajectories < 1) return std::numeric_limits<double>::quiet_NaN();
  const double mean_x = sum / samples, var_x = std::max(0.0, sum2 / samples - mean_x * mean_x);
  return std::sqrt(2.0 * trajectories * var_x) / std::fabs(total);
}

// Units of the scaled quantities (L*, sigma*_Z, T/T_unit): under the sawtooth wall lengths in
// v_W^2/g0 and temperatures in m v_W^2; under the thermal wall T_w/(m g0) and T_w.
struct ScaledUnits {
  double length, temperature;
};

inline ScaledUnits scaled_units(WallKind wall, double mass, double gravity, double v_wall, double wall_temperature) {
  if (wall == WallKind::thermal) return {wall_temperature / (mass * gravity), wall_temperature};
  return {v_wall * v_wall / gravity, mass * v_wall * v_wall};
}

inline ScaledUnits scaled_units(const SceneParams& s) {
  return scaled_units(s.wall, s.mass, s.gravity, s.v_wall, s.wall_temperature);
}

}  // namespace vp

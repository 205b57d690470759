#include "core/measure/frame.hpp"

#include <cmath>

#include "core/engine/engine.hpp"
#include "core/engine/constants.hpp"

namespace vp {

namespace {
constexpr int kHistBins = 60;
}  // namespace

Snapshot make_snapshot(const FrameView& view, double measured_time) {
  const Engine& e = view.engine;
  const SceneParams& s = e.scene();
  Snapshot snap;
  snap.n = s.n;
  snap.width = s.width;
  snap.diameter = s.diameter;
  snap.mass = s.mass;
  snap.mass_ratio = s.mass_ratio;
  snap.gravity = s.gravity;
  snap.v_wall = s.v_wall;
  snap.alpha = s.alpha;
  snap.alpha_p = s.alpha_p;
  snap.wall = wall_name(s.wall);
  snap.unit_length = s.wall == WallKind::thermal ? s.wall_temperature / (s.mass * s.gravity)
                                                 : s.v_wall * s.v_wall / s.gravity;
  snap.frame = view.index;
  snap.time = measured_time;
  snap.tau = e.tau();
  snap.piston_z = s.has_piston() ? e.piston_height_at(view.time) : 0;
  snap.piston_v = s.has_piston() ? e.piston_velocity_at(view.time) : 0;
  snap.x.resize(s.n);
  snap.z.resize(s.n);
  snap.speed.resize(s.n);
  for (int i = 0; i < s.n; ++i) {
    double x, z, vx, vz;
    e.disk_at(i, view.time, x, z, vx, vz);
    x -= s.width * std::floor(x / s.width);
    snap.x[i] = static_cast<float>(x);
    snap.z[i] = static_cast<float>(z);
    snap.speed[i] = static_cast<float>(std::sqrt(vx * vx + vz * vz));
  }
  snap.packing_fraction =
      snap.piston_z > 0 ? s.n * kPi * s.diameter * s.diameter / 4 / (s.width * snap.piston_z) : 0;

  const Tally& t = view.statistics;
  if (t.time > 0) {
    const double m1 = t.z1 / t.time, m2 = t.z2 / t.time, m3 = t.z3 / t.time, m4 = t.z4 / t.time;
    const double var = std::max(0.0, m2 - m1 * m1);
    snap.L = view.z_ref + m1;
    snap.sigma = std::sqrt(var);
    snap.ell3 = var > 0 ? (m3 - 3 * m1 * m2 + 2 * m1 * m1 * m1) / std::pow(var, 1.5) : 0;
    snap.ell4 = var > 0 ? (m4 - 4 * m1 * m3 + 6 * m1 * m1 * m2 - 3 * m1 * m1 * m1 * m1) / (var * var) : 0;
    snap.T_P = s.piston_mass() * t.v2 / t.time;
  } else {
    snap.L = snap.sigma = snap.ell3 = snap.ell4 = snap.T_P = std::nan("");
  }
  snap.T_L = t.layer_count > 0 ? 0.5 * (t.layer_kx + t.layer_kz) / t.layer_count : std::nan("");

  snap.hist_ell.assign(kHistBins, 0.0);
  const double total = view.dwell.total();
  if (total > 0 && snap.sigma > 0) {
    const double bw = 2 * snap.hist_range / kHistBins;
    // spread each height bin's time over the ell bins it overlaps, in proportion (no aliasing
    // between the two grids)
    for (std::size_t k = 0; k < view.dwell.time.size(); ++k) {
      const double z_lo = (view.dwell.first + static_cast<long long>(k)) * view.dwell.width;
      const double e_lo = (z_lo - snap.L) / snap.sigma + snap.hist_range;
      const double e_hi = e_lo + view.dwell.width / snap.sigma;
      const double density = view.dwell.time[k] / (e_hi - e_lo);
      for (long long b = static_cast<long long>(std::floor(e_lo / bw)); b * bw < e_hi; ++b) {
        if (b < 0 || b >= kHistBins) continue;
        const double overlap = std::min(e_hi, (b + 1) * bw) - std::max(e_lo, b * bw);
        if (overlap > 0) snap.hist_ell[static_cast<std::size_t>(b)] += density * overlap;
      }
    }
    for (auto& p : snap.hist_ell) p /= total * bw;
  }
  return snap;
}

}  // namespace vp

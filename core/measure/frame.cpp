#include "core/measure/frame.hpp"

#include <cmath>
#include <limits>

#include "core/engine/constants.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/periodic.hpp"
#include "core/measure/observables.hpp"

namespace vp {

namespace {
constexpr int kHistBins = 60;
}  // namespace

Snapshot make_snapshot(const FrameView& view, double measured_time) {
  const Engine& e = view.engine;
  const SceneParams& s = e.scene();
  Snapshot snap;
  snap.scene = s;
  const ScaledUnits units = scaled_units(s);
  snap.unit_length = units.length;
  snap.speed_unit = std::sqrt(units.temperature / s.mass);
  snap.speed_unit_name = s.wall == WallKind::thermal ? "sqrt(T_w/m)" : "v_W";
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
    x = wrap_periodic(x, s.width);
    snap.x[i] = static_cast<float>(x);
    snap.z[i] = static_cast<float>(z);
    snap.speed[i] = static_cast<float>(std::sqrt(vx * vx + vz * vz));
  }
  snap.packing_fraction = snap.piston_z > 0 ? s.n * kPi * s.diameter * s.diameter / 4 / (s.width * snap.piston_z) : 0;

  const PistonReadouts r = piston_readouts(view.statistics, view.z_ref, s.piston_mass());
  snap.L = r.L;
  snap.sigma = r.sigma;
  snap.ell3 = r.ell3;
  snap.ell4 = r.ell4;
  snap.T_P = r.T_P;
  snap.T_L = r.T_L;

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

Snapshot still_snapshot(const Engine& engine) {
  const Tally none;
  const DwellHistogram no_dwell;
  return make_snapshot(FrameView{engine, engine.now(), 0, false, none, no_dwell, 0}, 0);
}

}  // namespace vp

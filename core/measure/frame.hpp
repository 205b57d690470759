// What a renderer sees of a running trajectory: a read-only view at a frame time, and the
// plain snapshot drawn from it (positions on their parabolas at exactly that time, running
// statistics, the live histogram of ell). Nothing here changes the trajectory.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/engine/scene.hpp"
#include "core/engine/tally.hpp"

namespace vp {

class Engine;

struct FrameView {
  const Engine& engine;
  double time;                  // frame time, in the engine's current epoch
  std::uint64_t index;          // frame number
  bool measuring;               // false once the measurement is over (frames past its end)
  const Tally& statistics;      // running sums of the measurement so far
  const DwellHistogram& dwell;  // time the piston spent at each height so far
  double z_ref;                 // heights in `statistics` are measured from z_ref
};

using FrameHook = std::function<void(const FrameView&)>;

struct Snapshot {
  SceneParams scene;       // the scene the trajectory runs
  double unit_length = 1;  // v_W^2/g0 (sawtooth) or T_w/(m g0) (thermal)
  double speed_unit = 1;   // v_W (sawtooth) or sqrt(T_w/m) (thermal): the colour map's unit
  std::string speed_unit_name = "v_W";
  // A live simulation's snapshot (it has the live estimates below; readouts.hpp's live-only
  // rows), and one running its transient after a change: no statistics yet (the collisions per
  // particle still to run).
  bool live = false;
  bool settling = false;
  double settling_left = 0;
  // the state at the frame time
  std::uint64_t frame = 0;
  double time = 0;  // simulated time since the measurement began
  double tau = 0;   // collisions per particle so far
  double piston_z = 0, piston_v = 0;
  std::vector<float> x, z, speed;  // disk centres and speeds
  double packing_fraction = 0;     // N pi d^2/4 over the area W Z under the piston
  // running statistics of the measurement (NaN where none can be estimated: piston_readouts)
  double L = 0, sigma = 0, ell3 = 0, ell4 = 0, T_P = 0, T_L = 0;
  // Errors and the live simulation's own estimates (core/measure/live.hpp; NaN in movies,
  // whose statistics are the run's): of L, sigma_Z and T_P/T_L (jackknife over blocks), the
  // wall force over the weight, T_eff/T_P from the last two masses.
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double L_error = kNone, sigma_error = kNone, T_ratio_error = kNone;
  double force_balance = kNone, force_balance_error = kNone;
  double teff_over_tp = kNone, teff_over_tp_error = kNone;
  // time-weighted histogram of ell over [-hist_range, hist_range], with the running L, sigma
  double hist_range = 5;
  std::vector<double> hist_ell;  // densities
  // The gas's density profile averaged over the measurement so far (the live simulation's;
  // empty in movies, whose renderer then counts the disks of the frame): disks per unit height
  // in bins of profile_bin from z = 0, over profile_tau collisions per particle; in
  // equilibrium (thermal wall, elastic) the exact profile of point particles beside it
  // (exact_equilibrium.hpp), else empty.
  std::vector<double> profile, profile_exact;
  double profile_bin = 0, profile_tau = 0;
};

Snapshot make_snapshot(const FrameView& view, double measured_time);

// The bodies at the engine's now(), without statistics (a still of a given state).
Snapshot still_snapshot(const Engine& engine);

}  // namespace vp

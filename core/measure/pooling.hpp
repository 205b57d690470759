// The pooling stage of a run: the trajectories' bins grouped into blocks long against the
// slowest correlation time, and every estimate, histogram and profile the run reports. Plain
// data, written out by core/measure/run_output.hpp; nothing here formats text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/engine/engine.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/stationarity.hpp"
#include "core/measure/statistics.hpp"
#include "core/measure/trajectory.hpp"

namespace vp {

struct Blocking {
  std::uint64_t bins = 0;              // measurement bins of all trajectories
  int block_length = 1;                // bins per block
  std::size_t blocks = 0;              // blocks of all trajectories
  double correlation_time_bins = 0.5;  // slowest integrated autocorrelation time, in bins
  double bin_collisions_per_particle = 0;
};

struct PistonEstimates {
  Estimate L, sigma, ell3, ell4, T_P, sigma_over_L;
  Estimate corr_z_v, corr_z_v2;  // corr(Z, V) (zero in a steady state) and corr(Z, V^2)
};

struct LayerEstimates {
  bool sampled = false;  // false if no disk was ever within the layer
  Estimate T_L, T_L_x, T_L_z, T_P_over_T_L;
  double mean_count = 0;  // disks in the layer per sample
};

struct BalanceEstimates {
  Estimate wall_force_over_weight;
  bool has_power = false;  // sawtooth wall with any dissipation
  Estimate power_in_over_dissipated;
};

struct ScaledEstimates {  // sawtooth wall only
  bool present = false;
  Estimate L_star, sigma_star, sigma_over_L;
  double unit_length = 0;  // v_W^2/g0
};

struct BulkEstimates {  // periodic box only
  Estimate compressibility_factor;
  double packing_fraction = 0, henderson = 0;  // and Henderson's equation of state there
};

struct ProfileRow {
  double z, number_density, packing_fraction, temperature, temperature_x, temperature_z;
};

struct ProfileTable {
  std::vector<ProfileRow> rows;  // bins of MeasureConfig::profile_bin from z = 0
  double bin = 0;
  double max_packing_fraction = 0, max_packing_height = 0;
};

struct EllBin {  // time-weighted P(ell) from the pooled dwell times of Z
  double lo, hi, centre, p, p_error, gaussian;
};

struct JointBin {  // joint density of (ell, u = V/sigma_V) against the product of its marginals
  double ell_lo, ell_hi, u_lo, u_hi, p_joint, p_product;
};

struct JointZV {
  bool present = false;  // any uniform-in-time samples, and a spread of Z
  double samples = 0;
  double joint_product_distance = 0;  // total variation distance of joint and product
  std::vector<JointBin> bins;
};

struct RunEstimates {
  Blocking blocking;
  PistonEstimates piston;  // with a piston
  LayerEstimates layer;    // with a piston
  BalanceEstimates balance;
  ScaledEstimates scaled;
  BulkEstimates bulk;
  ProfileTable profiles;
  std::vector<EllBin> hist_ell;
  JointZV joint_zv;
  Stationarity stationarity;  // the headline estimates' first and last thirds
  Counters counts;            // the whole run, transients included
  // Each trajectory's state at the end of its measurement: events so far and Engine::state_hash
  // (a Simulation stepped as many events from the same seed and stream reaches the same hash).
  std::vector<std::uint64_t> final_events, final_state_hash;
};

// The slowest integrated autocorrelation time, in bins, of the series blocks are sized from
// (with a piston: its height and V^2, the wall's momentum, the layer's population and energy;
// the periodic box: the virial), each trajectory's bins a series. Runs and the live
// simulation block by it.
double slowest_correlation_time(const SceneParams& scene, const std::vector<std::vector<Tally>>& bins);

// Every estimate of a run from its trajectories' results, in trajectory order (deterministic).
RunEstimates pool_estimates(const SceneParams& scene, const std::vector<TrajectoryResult>& results,
                            const MeasureConfig& config);

}  // namespace vp

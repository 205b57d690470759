#include "core/measure/pooling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/engine/constants.hpp"
#include "core/measure/observables.hpp"

namespace vp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kZvBins = 24;       // bins of ell and of u per axis of the joint histogram
constexpr double kZvRange = 4.0;  // the joint histogram covers [-4, 4] in ell and in u

// The bins, blocked: blocks sized from the slowest of the measured correlation times (piston
// height and V^2, wall momentum, the layer's population and energy; the virial in the bulk).
struct Blocked {
  std::vector<Tally> blocks;
  std::vector<Tally> bins;  // every trajectory's, pooled (each estimate's correlation time)
  std::vector<Tally> per_trajectory;
  Blocking blocking;
};

Blocked block_bins(const SceneParams& scene, const std::vector<TrajectoryResult>& results, const MeasureConfig& cfg) {
  const int n_traj = static_cast<int>(results.size());
  std::vector<std::vector<Tally>> bins(n_traj);
  Blocked out;
  out.per_trajectory.resize(n_traj);
  for (int k = 0; k < n_traj; ++k) {
    bins[k] = results[k].bins;
    for (const auto& b : bins[k]) out.per_trajectory[k] += b;
  }
  const double tau_bins = slowest_correlation_time(scene, bins);
  Blocking& b = out.blocking;
  b.block_length = block_length_bins(tau_bins);
  out.blocks = make_blocks(bins, b.block_length);
  for (const auto& traj : bins) out.bins.insert(out.bins.end(), traj.begin(), traj.end());
  b.bins = static_cast<std::uint64_t>(bins.empty() ? 0 : bins[0].size()) * n_traj;
  b.blocks = out.blocks.size();
  b.correlation_time_bins = tau_bins;
  b.bin_collisions_per_particle = 2.0 * static_cast<double>(cfg.bin_pairs) / scene.n;
  return out;
}

// The piston's observables, the layer's temperature, the balances and the scaled quantities.
void piston_estimates(const SceneParams& scene, const Blocked& blocked, double z_ref, RunEstimates& out) {
  auto est = [&](const Estimator& f) {
    Estimate e = estimate(blocked.blocks, blocked.per_trajectory, f);
    add_correlation(e, blocked.bins, f);
    return e;
  };
  const double M = scene.piston_mass();
  auto L = [=](const Tally& t) { return piston_mean_height(t, z_ref); };
  auto sigma = [](const Tally& t) { return piston_height_sigma(t); };
  auto T_P = [=](const Tally& t) { return piston_temperature(t, M); };
  PistonEstimates& p = out.piston;
  p.L = est(L);
  p.sigma = est(sigma);
  p.ell3 = est(ell_third_moment);
  p.ell4 = est(ell_fourth_moment);
  p.T_P = est(T_P);
  p.sigma_over_L = est([=](const Tally& t) { return sigma(t) / L(t); });
  // Z and V: <Z V> = <d(Z^2/2)/dt> vanishes in a steady state, so corr(Z, V) is a check;
  // corr(Z, V^2) says whether the piston is hotter high or low.
  auto var_v = [](const Tally& t) { return time_mean(t.v2, t) - time_mean(t.v1, t) * time_mean(t.v1, t); };
  p.corr_z_v = est([=](const Tally& t) {
    return (time_mean(t.zv, t) - time_mean(t.z1, t) * time_mean(t.v1, t)) /
           std::sqrt(piston_height_variance(t) * var_v(t));
  });
  p.corr_z_v2 = est([](const Tally& t) {
    const double var_v2 = time_mean(t.v4, t) - time_mean(t.v2, t) * time_mean(t.v2, t);
    return (time_mean(t.zv2, t) - time_mean(t.z1, t) * time_mean(t.v2, t)) /
           std::sqrt(piston_height_variance(t) * var_v2);
  });

  Tally all;
  for (const auto& b : blocked.blocks) all += b;
  LayerEstimates& layer = out.layer;
  layer.sampled = all.layer_count > 0;
  if (layer.sampled) {
    layer.T_L = est(layer_temperature);
    layer.T_L_x = est([](const Tally& t) { return t.layer_kx / t.layer_count; });
    layer.T_L_z = est([](const Tally& t) { return t.layer_kz / t.layer_count; });
    layer.T_P_over_T_L = est([=](const Tally& t) { return T_P(t) / layer_temperature(t); });
  }
  layer.mean_count = all.samples > 0 ? all.layer_count / all.samples : 0.0;

  // Balance ratios: errors from their boundary terms (observables.hpp, balance_error).
  const int n_traj = static_cast<int>(blocked.per_trajectory.size());
  auto boundary_error = [&](double sum, double sum2, double total) {
    return balance_error(all.samples, sum, sum2, total, n_traj);
  };
  const double weight = total_weight(scene);
  BalanceEstimates& balance = out.balance;
  balance.wall_force_over_weight = est([=](const Tally& t) { return time_mean(t.wall_momentum, t) / weight; });
  balance.wall_force_over_weight.error = boundary_error(all.momentum_samples, all.momentum2_samples, weight * all.time);
  balance.wall_force_over_weight.tau_int_bins = balance.wall_force_over_weight.effective_samples = kNaN;
  if (scene.wall != WallKind::sawtooth) return;

  ScaledEstimates& scaled = out.scaled;
  const double unit = scaled_units(scene).length;
  scaled.present = true;
  scaled.unit_length = unit;
  scaled.L_star = est([=](const Tally& t) { return L(t) / unit; });
  scaled.sigma_star = est([=](const Tally& t) { return sigma(t) / unit; });
  scaled.sigma_over_L = est([=](const Tally& t) { return sigma(t) / L(t); });
  const double dissipated = all.loss_pair + all.loss_piston;
  balance.has_power = dissipated > 0;
  if (balance.has_power) {
    balance.power_in_over_dissipated =
        est([](const Tally& t) { return t.wall_energy / (t.loss_pair + t.loss_piston); });
    balance.power_in_over_dissipated.error = boundary_error(all.energy_samples, all.energy2_samples, dissipated);
    balance.power_in_over_dissipated.tau_int_bins = balance.power_in_over_dissipated.effective_samples = kNaN;
  }
}

// The periodic box's compressibility factor, and Henderson's equation of state to compare.
void bulk_estimates(const SceneParams& scene, const Blocked& blocked, RunEstimates& out) {
  const int n = scene.n;
  const Estimator z = [n](const Tally& t) { return compressibility_factor(t, n); };
  out.bulk.compressibility_factor = estimate(blocked.blocks, blocked.per_trajectory, z);
  add_correlation(out.bulk.compressibility_factor, blocked.bins, z);
  const double phi = scene.n * kPi * scene.diameter * scene.diameter / 4 / (scene.width * scene.height);
  out.bulk.packing_fraction = phi;
  out.bulk.henderson = (1 + phi * phi / 8) / ((1 - phi) * (1 - phi));
}

// Number density, packing fraction and temperatures in bins of height, pooled.
ProfileTable pooled_profiles(const SceneParams& scene, const std::vector<TrajectoryResult>& results,
                             const MeasureConfig& cfg) {
  Profiles prof;
  for (const auto& r : results) prof.add(r.profiles);
  ProfileTable table;
  table.bin = cfg.profile_bin;
  const double bin_area = scene.width * cfg.profile_bin;
  for (std::size_t k = 0; k < prof.count.size(); ++k) {
    const double zc = (k + 0.5) * cfg.profile_bin;
    const double density = prof.samples > 0 ? prof.count[k] / prof.samples / bin_area : 0;
    const double phi = density * kPi * scene.diameter * scene.diameter / 4;
    const double tx = prof.count[k] > 0 ? prof.kx[k] / prof.count[k] : 0;
    const double tz = prof.count[k] > 0 ? prof.kz[k] / prof.count[k] : 0;
    table.rows.push_back({zc, density, phi, 0.5 * (tx + tz), tx, tz});
    if (phi > table.max_packing_fraction) {
      table.max_packing_fraction = phi;
      table.max_packing_height = zc;
    }
  }
  return table;
}

// P(ell) from the pooled dwell times of Z, in ell = (Z - L)/sigma; the error of each bin from
// the spread of the trajectories' own histograms.
std::vector<EllBin> ell_histogram(const std::vector<TrajectoryResult>& results, const MeasureConfig& cfg, double L,
                                  double sigma) {
  const int n_traj = static_cast<int>(results.size());
  DwellHistogram pooled;
  pooled.width = cfg.dwell_width;
  for (const auto& r : results) pooled += r.dwell;
  const double total = pooled.total();
  std::vector<double> traj_total(n_traj);
  for (int k = 0; k < n_traj; ++k) traj_total[k] = results[k].dwell.total();
  std::vector<EllBin> out;
  for (std::size_t b = 0; b < pooled.time.size(); ++b) {
    const long long bin = pooled.first + static_cast<long long>(b);
    const double lo = (bin * cfg.dwell_width - L) / sigma, hi = ((bin + 1) * cfg.dwell_width - L) / sigma;
    const double width = hi - lo;
    const double p = pooled.time[b] / total / width;
    double perr = 0;
    if (n_traj >= 2) {
      double s = 0, s2 = 0;
      for (int k = 0; k < n_traj; ++k) {
        const auto& h = results[k].dwell;
        const long long idx = bin - h.first;
        const double t = (idx >= 0 && idx < static_cast<long long>(h.time.size())) ? h.time[idx] : 0;
        const double pk = traj_total[k] > 0 ? t / traj_total[k] / width : 0;
        s += pk;
        s2 += pk * pk;
      }
      const double mk = s / n_traj;
      perr = std::sqrt(std::max(0.0, (s2 / n_traj - mk * mk) * n_traj / (n_traj - 1)) / n_traj);
    }
    const double c = 0.5 * (lo + hi);
    out.push_back({lo, hi, c, p, perr, std::exp(-0.5 * c * c) / std::sqrt(2 * kPi)});
  }
  return out;
}

// Joint distribution of (ell, u = V/sigma_V) from the uniform-in-time samples, against the
// product of its marginals.
JointZV joint_height_velocity(const std::vector<TrajectoryResult>& results, double L, double sigma) {
  JointZV out;
  double v_mean = 0, v_sq = 0, count = 0;
  for (const auto& r : results)
    for (const auto& zv : r.zv_samples) {
      v_mean += zv[1];
      v_sq += zv[1] * zv[1];
      count += 1;
    }
  if (!(count > 0 && sigma > 0)) return out;
  std::vector<double> joint(kZvBins * kZvBins, 0.0), marg_ell(kZvBins, 0.0), marg_u(kZvBins, 0.0);
  v_mean /= count;
  const double sv = std::sqrt(std::max(0.0, v_sq / count - v_mean * v_mean));
  const double bw = 2 * kZvRange / kZvBins;
  auto bin_of = [&](double x) {
    const double b = std::floor((x + kZvRange) / bw);
    return b >= 0 && b < kZvBins ? static_cast<int>(b) : -1;
  };
  for (const auto& r : results)
    for (const auto& zv : r.zv_samples) {
      const int a = bin_of((zv[0] - L) / sigma), b = sv > 0 ? bin_of((zv[1] - v_mean) / sv) : -1;
      if (a >= 0) marg_ell[a] += 1;
      if (b >= 0) marg_u[b] += 1;
      if (a >= 0 && b >= 0) joint[a * kZvBins + b] += 1;
    }
  double distance = 0;
  for (int a = 0; a < kZvBins; ++a)
    for (int b = 0; b < kZvBins; ++b) {
      const double pj = joint[a * kZvBins + b] / count / (bw * bw);
      const double pp = marg_ell[a] / count * marg_u[b] / count / (bw * bw);
      distance += 0.5 * std::abs(pj - pp) * bw * bw;
      out.bins.push_back(
          {-kZvRange + a * bw, -kZvRange + (a + 1) * bw, -kZvRange + b * bw, -kZvRange + (b + 1) * bw, pj, pp});
    }
  out.present = true;
  out.samples = count;
  out.joint_product_distance = distance;
  return out;
}

Counters total_counts(const std::vector<TrajectoryResult>& results) {
  Counters c;
  for (const auto& r : results) {
    c.events += r.counters.events;
    c.pair += r.counters.pair;
    c.wall += r.counters.wall;
    c.piston += r.counters.piston;
    c.tc_elastic += r.counters.tc_elastic;
    c.crossings += r.counters.crossings;
  }
  return c;
}

}  // namespace

double slowest_correlation_time(const SceneParams& scene, const std::vector<std::vector<Tally>>& bins) {
  const std::size_t n = bins.size();
  std::vector<std::vector<double>> height(n), v2(n), wall(n), virial(n), layer_count(n), layer_energy(n);
  for (std::size_t k = 0; k < n; ++k)
    for (const auto& b : bins[k]) {
      if (b.time > 0) {
        height[k].push_back(b.z1 / b.time);
        v2[k].push_back(b.v2 / b.time);
        wall[k].push_back(b.wall_momentum / b.time);
        virial[k].push_back(b.virial / b.time);
      }
      if (b.samples > 0) {
        layer_count[k].push_back(b.layer_count / b.samples);
        layer_energy[k].push_back((b.layer_kx + b.layer_kz) / b.samples);
      }
    }
  if (!scene.has_piston()) return integrated_autocorrelation_time(virial);
  return std::max({integrated_autocorrelation_time(height), integrated_autocorrelation_time(v2),
                   integrated_autocorrelation_time(wall), integrated_autocorrelation_time(layer_count),
                   integrated_autocorrelation_time(layer_energy)});
}

RunEstimates pool_estimates(const SceneParams& scene, const std::vector<TrajectoryResult>& results,
                            const MeasureConfig& config) {
  RunEstimates out;
  const Blocked blocked = block_bins(scene, results, config);
  out.blocking = blocked.blocking;
  if (scene.has_piston())
    piston_estimates(scene, blocked, config.z_ref, out);
  else
    bulk_estimates(scene, blocked, out);
  out.profiles = pooled_profiles(scene, results, config);
  if (scene.has_piston()) {
    out.hist_ell = ell_histogram(results, config, out.piston.L.value, out.piston.sigma.value);
    out.joint_zv = joint_height_velocity(results, out.piston.L.value, out.piston.sigma.value);
  }
  out.stationarity = test_stationarity(scene, results, out.blocking.block_length, config.z_ref);
  out.counts = total_counts(results);
  for (const auto& r : results) {
    out.final_events.push_back(r.counters.events);
    out.final_state_hash.push_back(r.state_hash);
  }
  return out;
}

}  // namespace vp

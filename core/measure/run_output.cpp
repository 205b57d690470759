#include "core/measure/run_output.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/engine/format.hpp"

namespace vp {

namespace {

nlohmann::json value_error(const Estimate& e) {
  return {{"value", finite_or_null(e.value)},
          {"error", finite_or_null(e.error)},
          {"error_trajectories", finite_or_null(e.error_trajectories)},
          {"tau_int_bins", finite_or_null(e.tau_int_bins)},
          {"effective_samples", finite_or_null(e.effective_samples)}};
}

}  // namespace

nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json params_json(const SceneParams& scene) {
  nlohmann::json p;
  for (const SceneKey& key : scene_key_table()) {
    switch (key_type(key)) {
      case KeyType::integer:
        p[key.name] = std::stoull(scene_value_text(scene, key));
        break;
      case KeyType::real:
        p[key.name] = scene_number(scene, key);
        break;
      case KeyType::wall:
      case KeyType::text:
        p[key.name] = scene_value_text(scene, key);
        break;
    }
  }
  return p;
}

nlohmann::json summary_json(const SceneParams& scene, const RunEstimates& est, const RunTiming& timing) {
  nlohmann::json j;
  j["params"] = params_json(scene);
  if (scene.has_piston()) {
    const PistonEstimates& p = est.piston;
    j["piston"]["L"] = value_error(p.L);
    j["piston"]["sigma"] = value_error(p.sigma);
    j["piston"]["ell3"] = value_error(p.ell3);
    j["piston"]["ell4"] = value_error(p.ell4);
    j["piston"]["T_P"] = value_error(p.T_P);
    j["piston"]["sigma_over_L"] = value_error(p.sigma_over_L);
    j["zv"]["corr_z_v"] = value_error(p.corr_z_v);
    j["zv"]["corr_z_v2"] = value_error(p.corr_z_v2);
    if (est.layer.sampled) {
      j["gas"]["T_L"] = value_error(est.layer.T_L);
      j["gas"]["T_L_x"] = value_error(est.layer.T_L_x);
      j["gas"]["T_L_z"] = value_error(est.layer.T_L_z);
      j["gas"]["T_P_over_T_L"] = value_error(est.layer.T_P_over_T_L);
    }
    j["gas"]["layer"] = scene.layer;
    j["gas"]["layer_mean_count"] = est.layer.mean_count;
    j["balance"]["wall_force_over_weight"] = value_error(est.balance.wall_force_over_weight);
    if (est.scaled.present) {
      j["scaled"]["L_star"] = value_error(est.scaled.L_star);
      j["scaled"]["sigma_star"] = value_error(est.scaled.sigma_star);
      j["scaled"]["sigma_over_L"] = value_error(est.scaled.sigma_over_L);
      j["scaled"]["unit_length"] = est.scaled.unit_length;
    }
    if (est.balance.has_power)
      j["balance"]["power_in_over_dissipated"] = value_error(est.balance.power_in_over_dissipated);
  } else {
    j["bulk"]["compressibility_factor"] = value_error(est.bulk.compressibility_factor);
    j["bulk"]["packing_fraction"] = est.bulk.packing_fraction;
    j["bulk"]["henderson"] = est.bulk.henderson;
  }
  j["gas"]["max_packing_fraction"] = est.profiles.max_packing_fraction;
  j["gas"]["max_packing_height"] = est.profiles.max_packing_height;
  j["gas"]["profile_bin"] = est.profiles.bin;
  if (est.joint_zv.present) {
    j["zv"]["samples"] = est.joint_zv.samples;
    j["zv"]["joint_product_distance"] = est.joint_zv.joint_product_distance;
  }
  j["stationarity"] = stationarity_json(est.stationarity);
  const Counters& c = est.counts;
  j["counts"]["pair_collisions"] = c.pair;
  j["counts"]["wall_collisions"] = c.wall;
  j["counts"]["piston_collisions"] = c.piston;
  j["counts"]["tc_elastic"] = c.tc_elastic;
  j["counts"]["cell_crossings"] = c.crossings;
  j["counts"]["events"] = c.events;
  j["counts"]["collisions_per_particle"] = 2.0 * static_cast<double>(c.pair) / (scene.n * scene.trajectories);
  j["final"]["events"] = est.final_events;
  nlohmann::json hashes = nlohmann::json::array();
  for (const std::uint64_t h : est.final_state_hash) hashes.push_back(state_hash_text(h));
  j["final"]["state_hash"] = hashes;
  const Blocking& b = est.blocking;
  j["errors"]["method"] = "jackknife over blocks of all trajectories";
  j["errors"]["bins"] = b.bins;
  j["errors"]["block_length_bins"] = b.block_length;
  j["errors"]["blocks"] = b.blocks;
  j["errors"]["correlation_time_bins"] = b.correlation_time_bins;
  j["errors"]["bin_collisions_per_particle"] = b.bin_collisions_per_particle;
  j["complete"] = true;
  j["perf"]["wall_seconds"] = timing.wall_seconds;
  j["perf"]["cpu_seconds"] = timing.cpu_seconds;
  j["perf"]["resumed"] = timing.resumed;
  j["perf"]["collisions_per_second"] = static_cast<double>(c.pair) / timing.wall_seconds;
  j["perf"]["events_per_second"] = static_cast<double>(c.events) / timing.wall_seconds;
  return j;
}

std::string results_table(const SceneParams& scene, const RunEstimates& est, const RunTiming& timing) {
  std::ostringstream table;
  table << "vibropiston run: " << wall_name(scene.wall) << " wall, N = " << scene.n << ", W = " << scene.width << ", "
        << scene.trajectories << " trajectories x " << scene.duration << " collisions per particle\n";
  auto row = [&table](const std::string& name, const Estimate& e) {
    const ValueErrorText t = value_error_text(e.value, e.error);
    table << "  " << std::left << std::setw(28) << name << std::right << std::setw(14) << t.value << " +- " << std::left
          << std::setw(11) << t.error << "\n";
  };
  if (scene.has_piston()) {
    const PistonEstimates& p = est.piston;
    row("piston L", p.L);
    row("piston sigma_Z", p.sigma);
    row("piston <ell^3>", p.ell3);
    row("piston <ell^4>", p.ell4);
    row("piston T_P = M<V^2>", p.T_P);
    row("corr(Z, V)", p.corr_z_v);
    row("corr(Z, V^2)", p.corr_z_v2);
    if (est.layer.sampled) {
      row("gas T_L (layer " + format_number(scene.layer, 3) + ")", est.layer.T_L);
      row("gas T_L_x", est.layer.T_L_x);
      row("gas T_L_z", est.layer.T_L_z);
      row("T_P / T_L", est.layer.T_P_over_T_L);
    } else {
      table << "  gas T_L: no disk was ever within the layer of " << scene.layer << " below the piston\n";
    }
    row("wall force / weight", est.balance.wall_force_over_weight);
    if (est.scaled.present) {
      row("L* = L g0/v_W^2", est.scaled.L_star);
      row("sigma*_Z", est.scaled.sigma_star);
      row("sigma_Z / L", est.scaled.sigma_over_L);
    }
    if (est.balance.has_power) row("power in / dissipated", est.balance.power_in_over_dissipated);
  } else {
    row("compressibility factor PA/NT", est.bulk.compressibility_factor);
    table << "  (Henderson EOS at packing fraction " << format_number(est.bulk.packing_fraction, 4) << ": "
          << format_number(est.bulk.henderson, 6) << ")\n";
  }
  table << "  max packing fraction " << format_number(est.profiles.max_packing_fraction, 4)
        << " at z = " << format_number(est.profiles.max_packing_height, 5) << "\n";
  if (est.blocking.blocks < 20)
    table << "  warning: only " << est.blocking.blocks
          << " blocks long against the correlation time: error bars are rough; run longer\n";
  if (!est.stationarity.tested)
    table << "  stationarity not tested: too few bins in a third of the measurement; run longer\n";
  for (const std::string& drift : est.stationarity.drift_messages())
    table << "  warning: not stationary: " << drift << (est.stationarity.rough ? " (rough: a short run)" : "")
          << "; lengthen the transient\n";
  const Counters& c = est.counts;
  table << "  " << c.pair << " collisions, " << c.events << " events in " << format_number(timing.wall_seconds, 3)
        << " s (" << format_number(c.pair / timing.wall_seconds / 1e6, 3) << " M collisions/s)\n";
  return table.str();
}

std::string timeseries_csv(const std::vector<TrajectoryResult>& results) {
  std::ostringstream csv;
  csv << "trajectory,tau,t,Z,V\n" << std::setprecision(12);
  for (std::size_t k = 0; k < results.size(); ++k)
    for (const auto& s : results[k].series)
      csv << k << ',' << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3] << '\n';
  return csv.str();
}

std::string hist_ell_csv(const std::vector<EllBin>& bins) {
  std::ostringstream csv;
  csv << "ell_lo,ell_hi,ell,p,p_error,gaussian\n" << std::setprecision(10);
  for (const auto& b : bins)
    csv << b.lo << ',' << b.hi << ',' << b.centre << ',' << b.p << ',' << b.p_error << ',' << b.gaussian << '\n';
  return csv.str();
}

std::string hist_zv_csv(const JointZV& joint) {
  std::ostringstream csv;
  csv << "ell_lo,ell_hi,u_lo,u_hi,p_joint,p_product\n" << std::setprecision(10);
  for (const auto& b : joint.bins)
    csv << b.ell_lo << ',' << b.ell_hi << ',' << b.u_lo << ',' << b.u_hi << ',' << b.p_joint << ',' << b.p_product
        << '\n';
  return csv.str();
}

std::string profiles_csv(const ProfileTable& profiles) {
  std::ostringstream csv;
  csv << "z,number_density,packing_fraction,temperature,temperature_x,temperature_z\n";
  csv << std::setprecision(10);
  for (const auto& r : profiles.rows)
    csv << r.z << ',' << r.number_density << ',' << r.packing_fraction << ',' << r.temperature << ',' << r.temperature_x
        << ',' << r.temperature_z << '\n';
  return csv.str();
}

nlohmann::json interrupted_summary_json(const SceneParams& scene, const std::string& signal_name, double fraction,
                                        const std::string& resume_call) {
  nlohmann::json j;
  j["complete"] = false;
  j["interrupted_by"] = signal_name;
  j["progress"] = fraction;
  j["params"] = params_json(scene);
  j["checkpoint"] = "checkpoint.bin";
  j["resume"] = resume_call;
  return j;
}

bool holds_complete_summary(const std::string& dir) {
  const std::filesystem::path path = std::filesystem::path(dir) / "summary.json";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  std::ifstream in(path);
  try {
    nlohmann::json j;
    in >> j;
    return j.value("complete", true);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace vp

#include "core/measure/live_readouts.hpp"

#include "core/measure/run_output.hpp"

namespace vp {

nlohmann::json scene_values_json(const SceneParams& scene) {
  nlohmann::json j;
  for (const SceneKey& key : scene_key_table()) {
    const KeyType type = key_type(key);
    if (type == KeyType::integer || type == KeyType::real)
      j[key.name] = scene_number(scene, key);
    else
      j[key.name] = scene_value_text(scene, key);
  }
  return j;
}

nlohmann::json live_readouts(const LiveSimulation& live) {
  const Snapshot s = live.snapshot();
  const Readouts r = readouts_of(s);
  nlohmann::json j;
  j["tau"] = r.tau;
  j["z_star"] = finite_or_null(r.z_star);
  j["settling"] = s.settling;
  j["settling_left"] = s.settling_left;
  j["L_star"] = finite_or_null(r.L_star);
  j["sigma_star"] = finite_or_null(r.sigma_star);
  j["ell3"] = finite_or_null(r.ell3);
  j["ell4"] = finite_or_null(r.ell4);
  j["tp_over_tl"] = finite_or_null(r.tp_over_tl);
  j["tp_over_tl_error"] = finite_or_null(r.tp_over_tl_error);
  j["L_star_error"] = finite_or_null(r.L_star_error);
  j["sigma_star_error"] = finite_or_null(r.sigma_star_error);
  j["force_balance"] = finite_or_null(r.force_balance);
  j["force_balance_error"] = finite_or_null(r.force_balance_error);
  j["teff_over_tp"] = finite_or_null(r.teff_over_tp);
  j["teff_over_tp_error"] = finite_or_null(r.teff_over_tp_error);
  const ReadoutTexts t = readout_texts(r, " \u00b1 ");
  j["text"] = {{"tau", t.tau},
               {"z_star", t.z_star},
               {"L_star", t.L_star},
               {"sigma_star", t.sigma_star},
               {"ell3", t.ell3},
               {"ell4", t.ell4},
               {"tp_over_tl", t.tp_over_tl},
               {"force_balance", t.force_balance},
               {"teff_over_tp", t.teff_over_tp}};
  j["restart_tau"] = live.restart_tau();
  j["profile_tau"] = s.profile.empty() ? nlohmann::json() : nlohmann::json(s.profile_tau);
  j["hist_range"] = s.hist_range;
  j["hist_ell"] = s.settling ? std::vector<double>{} : s.hist_ell;
  j["speed_unit_name"] = s.speed_unit_name;
  j["scene"] = scene_values_json(live.scene());
  return j;
}

}  // namespace vp

#include "core/measure/live_readouts.hpp"

#include <utility>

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
  // the estimates, null where none can be shown
  const std::pair<const char*, double> estimates[] = {
      {"L_star", r.L_star},
      {"sigma_star", r.sigma_star},
      {"ell3", r.ell3},
      {"ell4", r.ell4},
      {"tp_over_tl", r.tp_over_tl},
      {"tp_over_tl_error", r.tp_over_tl_error},
      {"L_star_error", r.L_star_error},
      {"sigma_star_error", r.sigma_star_error},
      {"force_balance", r.force_balance},
      {"force_balance_error", r.force_balance_error},
      {"teff_over_tp", r.teff_over_tp},
      {"teff_over_tp_error", r.teff_over_tp_error},
  };
  for (const auto& [key, value] : estimates) j[key] = finite_or_null(value);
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

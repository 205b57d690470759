#include "core/measure/live_readouts.hpp"

#include <vector>

#include "core/measure/readouts.hpp"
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
  const std::vector<ReadoutValue> values = readouts_of(s);
  nlohmann::json j;
  j["settling"] = s.settling;
  j["settling_left"] = s.settling_left;
  // every readout of the table, and its error, null where none can be shown; the texts as
  // screens write them
  j["text"] = nlohmann::json::object();
  for (std::size_t k = 0; k < values.size(); ++k) {
    const ReadoutRow& row = readout_table()[k];
    j[row.key] = finite_or_null(values[k].value);
    if (*row.error_key) j[row.error_key] = finite_or_null(values[k].error);
    j["text"][row.key] = readout_text(row, values[k], " \u00b1 ");
  }
  j["restart_tau"] = live.restart_tau();
  j["profile_tau"] = s.profile.empty() ? nlohmann::json() : nlohmann::json(s.profile_tau);
  j["hist_range"] = s.hist_range;
  j["hist_ell"] = s.settling ? std::vector<double>{} : s.hist_ell;
  j["speed_unit_name"] = s.speed_unit_name;
  j["scene"] = scene_values_json(live.scene());
  return j;
}

}  // namespace vp

#include "core/measure/live_manifest.hpp"

#include "core/engine/scene.hpp"
#include "core/measure/lessons.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/readouts.hpp"

namespace vp {

namespace {

nlohmann::json presets_json() {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : live_presets()) j.push_back({{"name", p.name}, {"description", p.description}});
  return j;
}

nlohmann::json sliders_json() {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& s : live_sliders()) {
    nlohmann::json walls = nlohmann::json::array();
    for (WallKind w : {WallKind::sawtooth, WallKind::thermal, WallKind::periodic})
      if (scene_key_used(*find_scene_key(s.key), w)) walls.push_back(wall_name(w));
    j.push_back(
        {{"key", s.key}, {"label", s.label}, {"min", s.min}, {"max", s.max}, {"log", s.logarithmic}, {"walls", walls}});
  }
  return j;
}

// The scene keys a demo starts from (a path has no use in a page): its URL takes them.
nlohmann::json scene_keys_json() {
  nlohmann::json j = nlohmann::json::array();
  for (const SceneKey& key : scene_key_table()) {
    if (key_type(key) == KeyType::text) continue;
    j.push_back({{"name", key.name}, {"allowed", range_text(key)}, {"meaning", key.meaning}});
  }
  return j;
}

nlohmann::json actions_json() {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& a : live_actions()) {
    if (a.desktop_only) continue;
    j.push_back({{"key", a.key},
                 {"label", key_label(a.key)},
                 {"command", a.command_name},
                 {"help", a.help},
                 {"typed", a.typed},
                 {"button", a.button},
                 {"button_on", a.button_on},
                 {"place", a.page_place},
                 {"id", a.layout_name}});
  }
  return j;
}

nlohmann::json readouts_json() {
  nlohmann::json j = nlohmann::json::array();
  for (const ReadoutRow& r : readout_table())
    j.push_back({{"key", r.key},
                 {"label", r.label},
                 {"unit", r.unit},
                 {"error_key", r.error_key},
                 {"shown", r.shown == ReadoutShown::always ? "always" : "measuring"},
                 {"live_only", r.live_only},
                 {"watchable", r.watchable}});
  return j;
}

}  // namespace

nlohmann::json live_manifest(const std::vector<std::string>& views) {
  nlohmann::json j;
  j["presets"] = presets_json();
  j["sliders"] = sliders_json();
  j["scene_keys"] = scene_keys_json();
  j["pace"] = {
      {"min", kLivePace.min}, {"max", kLivePace.max}, {"initial", kLivePace.initial}, {"step", kLivePace.step}};
  j["actions"] = actions_json();
  j["readouts"] = readouts_json();
  j["lessons"] = lessons_json();
  j["views"] = views;
  return j;
}

}  // namespace vp

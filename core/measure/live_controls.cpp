#include "core/measure/live_controls.hpp"

#include <algorithm>

namespace vp {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

const LivePreset& preset_named(const std::string& name) {
  const auto& presets = live_presets();
  const auto it = std::find_if(presets.begin(), presets.end(), [&](const LivePreset& p) { return name == p.name; });
  if (it == presets.end()) throw InputError("preset '" + name + "' is not one of " + joined(live_preset_names()));
  return *it;
}

}  // namespace

const std::vector<LivePreset>& live_presets() {
  static const std::vector<LivePreset> presets = {
      {"default",
       {},
       "The research's column: 420 inelastic disks (alpha 0.95) on a sawtooth floor moving at v_W, under a "
       "piston 60 times a disk's mass. The piston floats where the gas's pressure holds it; the histogram of "
       "ell = (Z - L)/sigma_Z is near the unit Gaussian, and <ell^3>, <ell^4> say how far (0 and 3 for a "
       "Gaussian)."},
      {"light",
       {{"mass_ratio", "30"}},  // the research's first figure: M/m 30, 75, 150
       "A light piston (M/m 30, the research's first figure): it rides higher and its excursions are larger. "
       "Compare T_P/T_L with the equilibrium preset's: in a driven, inelastic gas the piston and the gas just "
       "below it need not share a temperature."},
      {"heavy",
       {{"mass_ratio", "150"}},
       "A heavy piston (M/m 150): it sinks and compresses the gas below it. The readouts say 'settling' while "
       "it falls to its new height and start only after the scene's transient, so the fall is not counted. "
       "Its excursions relative to its height, sigma_Z/L, are smaller."},
      {"dense",
       {{"v_wall", "4"}},  // reads well at full view
       "A slower floor (v_W 4): the same piston on a colder, denser gas, short enough to see every disk at true "
       "aspect, and its clusters."},
      {"equilibrium",
       {{"wall", "thermal"}, {"wall_temperature", "30"}, {"alpha", "1"}, {"alpha_p", "1"}},
       "An elastic gas (alpha = alpha_P = 1) on a thermal floor at T_w: nothing is lost, so this is thermal "
       "equilibrium. The piston's temperature equals the gas's (T_P/T_L near 1): the reference against which "
       "the driven presets are read."},
  };
  return presets;
}

std::vector<std::string> live_preset_names() {
  std::vector<std::string> names;
  for (const auto& p : live_presets()) names.push_back(p.name);
  return names;
}

SceneParams live_preset(const std::string& name, const SceneParams& base) {
  const LivePreset& preset = preset_named(name);
  SceneParams s = base;
  const SceneParams defaults;
  s.wall = defaults.wall;
  for (const auto& slider : live_sliders()) {
    const SceneKey& key = *find_scene_key(slider.key);
    set_scene_key(s, key.name, scene_value_text(defaults, key));
  }
  for (const auto& [key, value] : preset.changes) set_scene_key(s, key, value);
  return s;
}

std::string live_preset_description(const std::string& name) {
  return preset_named(name).description;
}

const std::vector<LiveSlider>& live_sliders() {
  static const std::vector<LiveSlider> sliders = {
      {"alpha", "alpha", 0.5, 1, false}, {"alpha_p", "alpha_P", 0.5, 1, false}, {"mass_ratio", "M/m", 1, 1000, true},
      {"v_wall", "v_W", 1, 200, true},   {"gravity", "gravity", 0.1, 10, true},
  };
  return sliders;
}

const LiveSlider* find_live_slider(const std::string& key) {
  const auto& sliders = live_sliders();
  const auto it = std::find_if(sliders.begin(), sliders.end(), [&](const LiveSlider& s) { return key == s.key; });
  return it == sliders.end() ? nullptr : &*it;
}

bool slider_applies(const LiveSlider& slider, const SceneParams& scene) {
  return scene_key_used(*find_scene_key(slider.key), scene.wall);
}

double LivePace::clamp(double tau_per_second) const {
  return std::min(max, std::max(min, tau_per_second));
}

const std::vector<LiveAction>& live_actions() {
  static const std::vector<LiveAction> actions = {
      {"space", LiveCommand::toggle_pause, "toggle_pause", "pause / resume", "Pause", "Resume", "pause", " ", false,
       "run"},
      {"s", LiveCommand::step, "step", "single step", "Step", "", "step", "s", false, "run"},
      {"r", LiveCommand::reset, "reset", "reset", "Reset", "", "reset", "r", false, "run"},
      {"n", LiveCommand::reseed, "reseed", "reseed", "Reseed", "", "reseed", "n", false, "run"},
      {"plus", LiveCommand::faster, "faster", "faster", "", "", "", "+=", false, ""},
      {"minus", LiveCommand::slower, "slower", "slower", "", "", "", "-", false, ""},
      {"v", LiveCommand::cycle_view, "cycle_view", "cycle views", "", "", "", "v", false, ""},
      {"l", LiveCommand::toggle_log_histogram, "toggle_log_histogram", "log-scale histogram", "", "", "", "l", false,
       ""},
      {"p", LiveCommand::screenshot, "screenshot", "screenshot (PNG)", "Screenshot", "", "screenshot", "p", false,
       "media"},
      {"m", LiveCommand::toggle_recording, "toggle_recording", "start / stop recording (MP4; WebM in a browser)",
       "Record video", "Stop recording", "record", "m", false, "media"},
      {"h", LiveCommand::toggle_help, "toggle_help", "this help", "", "", "", "h", false, ""},
      {"d", LiveCommand::describe, "describe", "describe the scene in words (for a screen reader)", "", "", "", "d",
       false, ""},
      {"right", LiveCommand::lesson_next, "lesson_next", "lesson: next step", "Next", "", "lesson-next", "ArrowRight",
       false, "lesson"},
      {"left", LiveCommand::lesson_back, "lesson_back", "lesson: step back", "Back", "", "lesson-back", "ArrowLeft",
       false, "lesson"},
      {"q", LiveCommand::quit, "quit", "quit", "", "", "", "", true, ""},
      {"escape", LiveCommand::quit, "quit", "quit", "", "", "", "", true, ""},
  };
  return actions;
}

const LiveAction* live_action(const std::string& key) {
  const auto& actions = live_actions();
  const auto it = std::find_if(actions.begin(), actions.end(), [&](const LiveAction& a) { return key == a.key; });
  return it == actions.end() ? nullptr : &*it;
}

std::vector<std::string> live_key_names() {
  std::vector<std::string> names;
  for (const auto& a : live_actions()) names.push_back(a.key);
  return names;
}

std::string key_label(const std::string& key) {
  if (key == "plus") return "+";
  if (key == "minus") return "-";
  if (key == "escape") return "Esc";
  if (key == "right") return "Right";
  if (key == "left") return "Left";
  return key;
}

std::vector<std::string> live_help_lines() {
  std::vector<std::string> lines;
  for (const auto& a : live_actions()) {
    std::string key = key_label(a.key);
    key.resize(std::max<std::size_t>(key.size(), 7), ' ');
    lines.push_back(key + a.help);
  }
  lines.push_back("wheel  zoom the close-up; drag: pan it");
  lines.push_back("Sliders restart the statistics (orange mark in Z*(tau)).");
  return lines;
}

std::string live_button_label(const LiveAction& action, bool on) {
  const std::string label = on && *action.button_on ? action.button_on : action.button;
  return label + " (" + key_label(action.key) + ")";
}

}  // namespace vp

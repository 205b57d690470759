// The live demos' controls, one table each for every front end (`vibropiston view` and the
// browser page, which reads them from the module at load through live_manifest.hpp): the
// presets, the sliders, the pace, and the actions behind keys, buttons, help and scripts.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/engine/scene.hpp"

namespace vp {

// ---- presets ------------------------------------------------------------------------------
// A preset puts the sliders' keys and the wall back to their defaults, then applies its
// changes; the base scene's size, seed and run lengths are kept.
struct LivePreset {
  const char* name;
  std::vector<std::pair<const char*, const char*>> changes;  // scene keys and values, as --set takes them
  const char* description;  // what it shows and what to watch (for the front ends' help)
};

const std::vector<LivePreset>& live_presets();
std::vector<std::string> live_preset_names();
// The preset `name` on top of `base`; InputError naming the presets for another name.
SceneParams live_preset(const std::string& name, const SceneParams& base);
std::string live_preset_description(const std::string& name);

// ---- sliders and pace -----------------------------------------------------------------------
// A live parameter: a scene key changed while the simulation runs (its values checked by the
// scene table), with the range the sliders offer.
struct LiveSlider {
  const char* key;    // the scene key
  const char* label;  // as shown
  double min, max;
  bool logarithmic;
};

const std::vector<LiveSlider>& live_sliders();
const LiveSlider* find_live_slider(const std::string& key);
// Whether the scene's wall uses a slider's key (v_W only with the sawtooth wall).
bool slider_applies(const LiveSlider& slider, const SceneParams& scene);

// The pace: collisions per particle per second of the shown simulation.
struct LivePace {
  double min = 1, max = 2000, initial = 50;
  double step = 1.5;  // faster multiplies by it, slower divides
  double clamp(double tau_per_second) const;
};
inline constexpr LivePace kLivePace{};

// ---- actions --------------------------------------------------------------------------------
enum class LiveCommand {
  toggle_pause,
  step,
  reset,
  reseed,
  cycle_view,
  toggle_log_histogram,
  toggle_help,
  describe,
  screenshot,
  toggle_recording,
  faster,
  slower,
  lesson_next,
  lesson_back,
  quit,
};

struct LiveAction {
  const char* key;  // its key's name: a letter, "space", "plus", "minus", "escape", "right" or "left" (scripts use it)
  LiveCommand command;
  const char* command_name;  // the command as the page names it
  const char* help;          // what it does, for the help panels
  const char* button;        // its button's label in the viewer's controls ("" if it has none)
  const char* button_on;     // the label while the toggle is on (pause: "Resume"), or ""
  const char* layout_name;   // the button's name in --layout-file ("" if it has none)
  const char* typed;  // what a browser reports for it (KeyboardEvent.key): characters, each one key, or one key's name
  bool desktop_only;  // (quit: a page is closed by its browser)
  const char* page_place;  // where the page puts its button: "run" (beside the sliders), "media" (below the
                           // charts), "lesson" (the lesson panel), "" for none
};

const std::vector<LiveAction>& live_actions();
// The action of a key name, or nullptr.
const LiveAction* live_action(const std::string& key);
// Every key name, in the table's order (scripts check theirs against it).
std::vector<std::string> live_key_names();
// How a key is shown in help: "+" for plus, "Esc" for escape, "Right" for right.
std::string key_label(const std::string& key);
// The help panel: a line per action, "KEY  what it does".
std::vector<std::string> live_help_lines();
// A button's label with its key, as "Pause (space)".
std::string live_button_label(const LiveAction& action, bool on);

}  // namespace vp

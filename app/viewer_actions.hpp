// The viewer's actions: one table from which its key handling, its buttons and its help panel
// are all drawn, and from which scripts (`key NAME`) take their key names.
#pragma once

#include <string>
#include <vector>

namespace vp::cli {

enum class ViewerCommand {
  toggle_pause,
  step,
  reset,
  reseed,
  cycle_view,
  toggle_log_histogram,
  toggle_help,
  screenshot,
  toggle_recording,
  faster,
  slower,
  quit,
};

struct ViewerAction {
  const char* key;  // its key's name: a letter, "space", "plus", "minus" or "escape"
  ViewerCommand command;
  const char* help;         // what it does, for the help panel
  const char* button;       // its button's label in the controls ("" if it has none)
  const char* button_on;    // the label while the toggle is on (pause: "Resume"), or ""
  const char* layout_name;  // the button's name in --layout-file ("" if it has none)
};

const std::vector<ViewerAction>& viewer_actions();
// The action of a key name, or nullptr.
const ViewerAction* viewer_action(const std::string& key);
// Every key name, in the table's order (scripts check theirs against it).
std::vector<std::string> viewer_key_names();
// The help panel: a line per action, "KEY  what it does".
std::vector<std::string> viewer_help_lines();
// A button's label with its key, as "Pause (space)".
std::string viewer_button_label(const ViewerAction& action, bool on);

}  // namespace vp::cli

#include "app/viewer_actions.hpp"

#include <algorithm>

namespace vp::cli {

const std::vector<ViewerAction>& viewer_actions() {
  static const std::vector<ViewerAction> actions = {
      {"space", ViewerCommand::toggle_pause, "pause / resume", "Pause", "Resume", "pause"},
      {"s", ViewerCommand::step, "single step", "Step", "", "step"},
      {"r", ViewerCommand::reset, "reset", "Reset", "", "reset"},
      {"n", ViewerCommand::reseed, "reseed", "Reseed", "", "reseed"},
      {"plus", ViewerCommand::faster, "faster", "", "", ""},
      {"minus", ViewerCommand::slower, "slower", "", "", ""},
      {"v", ViewerCommand::cycle_view, "cycle views", "", "", ""},
      {"l", ViewerCommand::toggle_log_histogram, "log-scale histogram", "", "", ""},
      {"p", ViewerCommand::screenshot, "screenshot (PNG)", "Screenshot", "", "screenshot"},
      {"m", ViewerCommand::toggle_recording, "start / stop MP4", "Record MP4", "Stop recording", "record"},
      {"h", ViewerCommand::toggle_help, "this help", "", "", ""},
      {"q", ViewerCommand::quit, "quit", "", "", ""},
      {"escape", ViewerCommand::quit, "quit", "", "", ""},
  };
  return actions;
}

const ViewerAction* viewer_action(const std::string& key) {
  const auto& actions = viewer_actions();
  const auto it = std::find_if(actions.begin(), actions.end(), [&](const ViewerAction& a) { return key == a.key; });
  return it == actions.end() ? nullptr : &*it;
}

std::vector<std::string> viewer_key_names() {
  std::vector<std::string> names;
  for (const auto& a : viewer_actions()) names.push_back(a.key);
  return names;
}

namespace {

std::string key_label(const std::string& key) {
  if (key == "plus") return "+";
  if (key == "minus") return "-";
  if (key == "escape") return "Esc";
  return key;
}

}  // namespace

std::vector<std::string> viewer_help_lines() {
  std::vector<std::string> lines;
  for (const auto& a : viewer_actions()) {
    std::string key = key_label(a.key);
    key.resize(std::max<std::size_t>(key.size(), 7), ' ');
    lines.push_back(key + a.help);
  }
  lines.push_back("wheel  zoom the close-up; drag: pan it");
  lines.push_back("Sliders restart the statistics (orange mark in Z*(tau)).");
  return lines;
}

std::string viewer_button_label(const ViewerAction& action, bool on) {
  const std::string label = on && *action.button_on ? action.button_on : action.button;
  return label + " (" + key_label(action.key) + ")";
}

}  // namespace vp::cli

// Scripted input for the viewer (tests, reproducible demos): one action a line,
//   at FRAME ACTION [ARGS]
// with actions key NAME, set KEY VALUE, preset NAME, pause, resume, step, screenshot FILE,
// quit. Blank lines and lines starting with # are skipped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vp::cli {

struct ScriptAction {
  std::uint64_t frame = 0;
  std::string action;  // key, set, preset, pause, resume, step, screenshot, quit
  std::vector<std::string> args;
  int line = 0;
};

// Throws vp::InputError "script 'FILE' line N: ..." on a bad line. Actions come back sorted
// by frame (stable: lines of one frame keep their order).
std::vector<ScriptAction> load_script(const std::string& path, const std::vector<std::string>& keys,
                                      const std::vector<std::string>& presets,
                                      const std::vector<std::string>& settable);

}  // namespace vp::cli

#include "app/viewer_script.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/engine/scene.hpp"

namespace vp::cli {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

std::vector<ScriptAction> load_script(const std::string& path, const std::vector<std::string>& keys,
                                      const std::vector<std::string>& presets,
                                      const std::vector<std::string>& settable) {
  std::ifstream in(path);
  if (!in) throw InputError("--script '" + path + "': cannot read the file");
  std::vector<ScriptAction> actions;
  std::string text;
  int line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    auto fail = [&](const std::string& what) {
      throw InputError("script '" + path + "' line " + std::to_string(line_no) + ": " + what);
    };
    std::istringstream words(text);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty() || w[0][0] == '#') continue;
    if (w[0] != "at" || w.size() < 3) fail("expected 'at FRAME ACTION [ARGS]'");
    char* end = nullptr;
    errno = 0;
    const unsigned long long frame = std::strtoull(w[1].c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE || w[1][0] == '-') fail("FRAME '" + w[1] + "' is not a frame number");
    ScriptAction a;
    a.frame = frame;
    a.action = w[2];
    a.args.assign(w.begin() + 3, w.end());
    a.line = line_no;
    auto want_args = [&](std::size_t n, const char* usage) {
      if (a.args.size() != n) fail(std::string("usage: at FRAME ") + usage);
    };
    if (a.action == "key") {
      want_args(1, "key NAME");
      if (std::find(keys.begin(), keys.end(), a.args[0]) == keys.end())
        fail("unknown key '" + a.args[0] + "' (allowed: " + join(keys) + ")");
    } else if (a.action == "set") {
      want_args(2, "set KEY VALUE");
      if (std::find(settable.begin(), settable.end(), a.args[0]) == settable.end())
        fail("'" + a.args[0] + "' is not a slider (allowed: " + join(settable) + ")");
      errno = 0;
      const double v = std::strtod(a.args[1].c_str(), &end);
      if (*end != '\0' || errno == ERANGE || v != v) fail("VALUE '" + a.args[1] + "' is not a number");
    } else if (a.action == "preset") {
      want_args(1, "preset NAME");
      if (std::find(presets.begin(), presets.end(), a.args[0]) == presets.end())
        fail("unknown preset '" + a.args[0] + "' (allowed: " + join(presets) + ")");
    } else if (a.action == "screenshot") {
      want_args(1, "screenshot FILE.png");
    } else if (a.action == "pause" || a.action == "resume" || a.action == "step" || a.action == "quit") {
      want_args(0, a.action.c_str());
    } else {
      fail("unknown action '" + a.action + "' (allowed: key, set, preset, pause, resume, step, screenshot, quit)");
    }
    actions.push_back(a);
  }
  std::stable_sort(actions.begin(), actions.end(),
                   [](const ScriptAction& x, const ScriptAction& y) { return x.frame < y.frame; });
  return actions;
}

}  // namespace vp::cli

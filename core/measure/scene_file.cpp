#include "core/measure/scene_file.hpp"

#include <toml++/toml.h>

#include <fstream>
#include <sstream>

#include "core/engine/format.hpp"

namespace vp {

void load_scene_file(SceneParams& s, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("scene file '" + path + "': cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  load_scene_text(s, text.str(), path);
}

void load_scene_text(SceneParams& s, const std::string& text, const std::string& path) {
  toml::table table;
  try {
    table = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    std::string what(e.description());
    for (auto& c : what)
      if (c == '\n') c = ' ';
    throw InputError("scene file '" + path + "' line " + std::to_string(where.line) + ": " + what);
  }
  for (const auto& [name, node] : table) {
    std::string key(name.str());
    std::string text;
    if (auto v = node.as_integer())
      text = std::to_string(v->get());
    else if (auto f = node.as_floating_point())
      text = format_number(f->get());
    else if (auto str = node.as_string())
      text = str->get();
    else if (auto b = node.as_boolean())
      text = b->get() ? "true" : "false";
    else
      throw InputError("scene file '" + path + "' key '" + key +
                       "': expected a number or a string (scene files are flat: no tables or arrays)");
    try {
      check_key_value_type(key, node.is_string(), text);
    } catch (const InputError& e) {
      throw InputError("scene file '" + path + "' line " + std::to_string(node.source().begin.line) + ": " + e.what());
    }
    set_scene_key(s, key, text);
  }
}

}  // namespace vp

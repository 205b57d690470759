// Scene files: flat TOML tables of the scene keys (core/engine/scene.hpp), read on top of a
// scene. Kept out of the engine, which depends on the standard library only.
#pragma once

#include <string>

#include "core/engine/scene.hpp"

namespace vp {

// Reads a flat TOML scene file on top of `scene`; throws InputError on unknown keys,
// wrong types and malformed TOML (with file and line).
void load_scene_file(SceneParams& scene, const std::string& path);
// The same from the file's text (`path` names it in errors).
void load_scene_text(SceneParams& scene, const std::string& text, const std::string& path);

}  // namespace vp

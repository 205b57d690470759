// libFuzzer target: scene files. Any input must give a scene or an InputError, never a crash,
// a hang or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/engine/scene.hpp"
#include "core/measure/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vp::SceneParams scene;
  try {
    vp::load_scene_text(scene, text, "fuzz.toml");
    vp::validate_scene(scene);
  } catch (const vp::InputError&) {
  }
  return 0;
}

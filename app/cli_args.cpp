// Arguments the subcommands share: the scene from a file and --set, threads, quiet, a frame size.
#include <cstdio>
#include <string>

#include "app/bundled.hpp"
#include "app/cli.hpp"
#include "core/measure/scene_file.hpp"

namespace vp::cli {

void add_scene_options(CLI::App* app, SceneArgs& args) {
  app->add_option("--scene", args.scene_file,
                  "Scene file (flat TOML keys), or a bundled scene by name (e.g. equilibrium)");
  app->add_option("--set", args.sets, "Override a scene key: --set KEY=VALUE (repeatable)")->take_all();
}

void add_threads_option(CLI::App* app, int& threads, const std::string& help) {
  app->add_option("--threads", threads, help + " (default: all cores)")->check(CLI::Range(0, 4096));
}

void add_quiet_flag(CLI::App* app, bool& quiet, const std::string& what) {
  app->add_flag("--quiet", quiet, "No progress " + what + " on stderr");
}

SceneParams resolve_scene(const std::string& scene_file, const std::vector<std::string>& sets, SceneParams scene) {
  if (!scene_file.empty()) {
    if (const auto b = bundled(scene_file, "scenes"))
      load_scene_text(scene, std::string(b->contents), "scene '" + b->name + "' (bundled)");
    else
      load_scene_file(scene, scene_file);
  }
  for (const auto& kv : sets) set_scene_assignment(scene, kv, "--set ");
  validate_scene(scene);
  for (const auto& line : scene_warnings(scene)) std::fprintf(stderr, "vibropiston: warning: %s\n", line.c_str());
  return scene;
}

Plan load_plan_argument(const std::string& argument) {
  if (const auto b = bundled(argument, "plans")) return parse_plan(std::string(b->contents), b->name + ".toml");
  return load_plan(argument);
}

std::string sweep_profile(const Plan& plan, const std::string& asked, bool given) {
  if (given || plan.profiles.count(asked) || plan.profiles.size() != 1) return asked;
  return plan.profiles.begin()->first;
}

FrameSize parse_size(const std::string& text, const FrameSize& smallest, int largest) {
  FrameSize size;
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("x");
    std::size_t used = 0;
    size.width = std::stoi(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument("w");
    const std::string rest = text.substr(x + 1);
    size.height = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("h");
  } catch (const std::exception&) {
    throw InputError("--size '" + text + "': expected WxH, e.g. 1280x720");
  }
  if (size.width < smallest.width || size.height < smallest.height || size.width > largest || size.height > largest)
    throw InputError("--size '" + text + "': width in [" + std::to_string(smallest.width) + ", " +
                     std::to_string(largest) + "], height in [" + std::to_string(smallest.height) + ", " +
                     std::to_string(largest) + "]");
  return size;
}

}  // namespace vp::cli

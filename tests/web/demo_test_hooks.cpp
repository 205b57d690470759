// The page's test hooks, linked into the test build of the module only (site-test/, which the
// page's test and bench/web_speed.sh serve): a native state file loaded, advanced and drawn
// through the page's own renderer, and the engine's speed without drawing.
//   const hooks = new module.TestHooks(page.demo);  hooks.load_state(text); ...
#include <emscripten/bind.h>

#include <sstream>

#include "bench/engine_rate.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/format.hpp"
#include "core/measure/state_file.hpp"
#include "web/demo.hpp"

namespace vp::web {

class TestHooks {
 public:
  explicit TestHooks(Demo& demo) : demo_(demo) {}

  // A fresh engine from a state file written natively (tests/web/state_tool); "" or why not.
  std::string load_state(const std::string& text) {
    return guarded([&] {
      const EngineStart start = parse_state_file(text, "state file");
      engine_ = std::make_unique<Engine>(start.scene, start.disks, start.piston, start.stream);
    });
  }
  // Advances the loaded engine by `events` and returns its state hash (hex), or "error: ...".
  std::string advance_state(double events) {
    if (!engine_) return "error: no state loaded";
    std::string hash;
    const std::string failure = guarded([&] {
      engine_->advance_events(static_cast<std::uint64_t>(events));
      hash = state_hash_text(engine_->state_hash());
    });
    return failure.empty() ? hash : "error: " + failure;
  }
  // The state hash (hex) after `events` events from a scene's random start, the scene given as
  // "KEY=VALUE" lines (its seed among them), as `state_tool seed` computes it natively; or
  // "error: ...".
  std::string seed_hash(const std::string& keys, double events) {
    std::string hash;
    const std::string failure = guarded([&] {
      SceneParams scene;
      std::istringstream lines(keys);
      for (std::string kv; std::getline(lines, kv);) set_scene_assignment(scene, kv);
      Engine engine(scene, 0);
      engine.advance_events(static_cast<std::uint64_t>(events));
      hash = state_hash_text(engine.state_hash());
    });
    return failure.empty() ? hash : "error: " + failure;
  }
  // Draws the loaded engine's bodies as a still, as render_state does natively; "" or why not.
  std::string draw_state(int width, int height, const std::string& mode) {
    if (!engine_) return "no state loaded";
    return demo_.draw_still(still_snapshot(*engine_), width, height, mode);
  }
  // Engine speed without drawing, as bench/engine_rate.hpp measures it natively.
  double engine_rate(double events) { return bench::default_scene_collision_rate(static_cast<std::uint64_t>(events)); }

 private:
  Demo& demo_;
  std::unique_ptr<Engine> engine_;
};

}  // namespace vp::web

EMSCRIPTEN_BINDINGS(vibropiston_test_hooks) {
  using vp::web::TestHooks;
  emscripten::class_<TestHooks>("TestHooks")
      .constructor<vp::web::Demo&>()
      .function("load_state", &TestHooks::load_state)
      .function("advance_state", &TestHooks::advance_state)
      .function("seed_hash", &TestHooks::seed_hash)
      .function("draw_state", &TestHooks::draw_state)
      .function("engine_rate", &TestHooks::engine_rate);
}

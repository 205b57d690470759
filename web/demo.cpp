// The page's entry point: the shared live simulation (core/measure/live) and the shared scene
// renderer (render/scene_renderer) behind one small class that the page's JavaScript drives
// through embind. The page owns the pace (requestAnimationFrame), the controls and the charts;
// everything that decides what the numbers mean lives in LiveSimulation, as for `view`.
#include <emscripten/bind.h>
#include <emscripten/html5.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/engine_rate.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/format.hpp"
#include "core/measure/frame.hpp"
#include "core/measure/live.hpp"
#include "core/measure/live_readouts.hpp"
#include "core/measure/run_output.hpp"
#include "core/measure/state_file.hpp"
#include "render/column_view.hpp"
#include "render/scene_renderer.hpp"

namespace vp::web {

namespace {

const char* kCanvas = "#scene";

// The pixel rectangle of a view, for the page's tests: where the renderer put it.
nlohmann::json placement_json(const render::ViewPlacement& v) {
  return {
      {"shown", v.shown}, {"x", v.rect.x}, {"y", v.rect.y}, {"w", v.rect.w}, {"h", v.rect.h},
      {"x0", v.x0},       {"x1", v.x1},    {"z0", v.z0},    {"z1", v.z1},    {"pixels_per_unit", v.pixels_per_unit}};
}

}  // namespace

// Every call that can fail returns "" or the one-line message (the page shows it); embind
// would otherwise turn a C++ exception into an opaque number.
class Demo {
 public:
  Demo() : live_(SceneParams{}) {}

  // The WebGL2 context on the page's canvas; "" or why there is none.
  std::string open_canvas(int width, int height) {
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;
    attributes.minorVersion = 0;
    attributes.alpha = false;
    attributes.antialias = false;             // (the disk shader anti-aliases its own rims)
    attributes.preserveDrawingBuffer = true;  // screenshots and recordings read the last frame
    context_ = emscripten_webgl_create_context(kCanvas, &attributes);
    if (context_ <= 0) return "this browser offers no WebGL2 context (needed to draw the disks)";
    emscripten_webgl_make_context_current(context_);
    return guarded([&] {
      renderer_ = std::make_unique<render::SceneRenderer>();
      resize(width, height);
    });
  }
  void resize(int width, int height) {
    width_ = std::max(16, width);
    height_ = std::max(16, height);
    emscripten_set_canvas_element_size(kCanvas, width_, height_);
  }

  // One frame: the simulation moved on by `tau` collisions per particle (0: paused), then drawn.
  std::string frame(double tau) {
    const std::string failure = guarded([&] {
      if (tau > 0) live_.advance(tau);
    });
    if (!failure.empty()) {
      live_.reset();  // a state that draws; the page stops and shows the message
      column_.reset();
    }
    draw(tau > 0);
    return failure.empty() ? "" : "engine stopped: " + failure;
  }

  std::string set(const std::string& key, double value) {
    return guarded([&] { live_.set(key, value); });
  }
  std::string preset(const std::string& name) {
    return guarded([&] {
      live_.apply(live_preset(name, live_.scene()));
      column_.reset();
    });
  }
  std::string set_view(const std::string& name) {
    return guarded([&] { view_.mode = render::view_mode_named(name, "view"); });
  }
  void set_closeup_zoom(double zoom) { view_.closeup_zoom = std::max(0.05, zoom); }
  void reset() {
    live_.reset();
    column_.reset();
  }
  std::string reseed(double seed) {
    if (!(seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
      return "'seed' = " + format_number(seed) + " is out of range: a whole number from 0 to 2^53";
    live_.reseed(static_cast<std::uint64_t>(seed));
    column_.reset();
    return "";
  }

  // The readouts as the movie's overlay has them (core/measure/live_readouts.hpp).
  std::string readouts() const { return live_readouts(live_).dump(); }
  // Where the last frame put things (pixels, origin top left), for the page's own tests.
  std::string layout() const {
    const Snapshot& s = last_snapshot_;
    nlohmann::json j;
    j["mode"] = render::view_mode_name(layout_.mode);
    j["stretched"] = placement_json(layout_.stretched);
    j["column"] = placement_json(layout_.column);
    j["closeup"] = placement_json(layout_.closeup);
    j["piston_z"] = s.piston_z;
    j["L"] = finite_or_null(s.L);
    nlohmann::json disks = nlohmann::json::array();
    for (std::size_t i = 0; i < s.x.size() && i < 64; ++i) disks.push_back({s.x[i], s.z[i]});
    j["disks"] = disks;
    j["diameter"] = s.diameter;
    j["width"] = s.width;
    return j.dump();
  }

  // ---- the same physics, bit for bit (tests) -------------------------------------------
  // A fresh engine from a state file written natively (`vibropiston state write`); "" or why not.
  std::string load_state(const std::string& text) {
    return guarded([&] {
      const EngineStart start = parse_state_file(text, "state file");
      state_engine_ = std::make_unique<Engine>(start.scene, start.disks, start.piston, start.stream);
    });
  }
  // Advances the loaded engine by `events` and returns its state hash (hex), or "error: ...".
  std::string advance_state(double events) {
    if (!state_engine_) return "error: no state loaded";
    std::string hash;
    const std::string failure = guarded([&] {
      state_engine_->advance_events(static_cast<std::uint64_t>(events));
      hash = state_hash_text(state_engine_->state_hash());
    });
    return failure.empty() ? hash : "error: " + failure;
  }
  // Draws the loaded engine's bodies as a still (no statistics), as render_state does
  // natively, into the canvas at width x height; "" or why not.
  std::string draw_state(int width, int height, const std::string& mode) {
    if (!state_engine_ || !renderer_) return "no state loaded, or no canvas";
    return guarded([&] {
      resize(width, height);
      render::ViewOptions options;
      options.mode = render::view_mode_named(mode, "mode");
      const Snapshot still = still_snapshot(*state_engine_);
      render::ColumnTop top;
      layout_ = renderer_->draw(still, {0, 0, width_, height_}, options, top.update(still, false), width_, height_);
    });
  }

  // Engine speed without drawing, as bench/engine_rate.hpp measures it natively.
  double engine_rate(double events) { return bench::default_scene_collision_rate(static_cast<std::uint64_t>(events)); }

 private:
  template <class F>
  std::string guarded(F&& f) {
    try {
      f();
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  void draw(bool moving) {
    if (!renderer_) return;
    last_snapshot_ = live_.snapshot();
    const double column_top = column_.update(last_snapshot_, moving);
    layout_ = renderer_->draw(last_snapshot_, {0, 0, width_, height_}, view_, column_top, width_, height_);
  }

  LiveSimulation live_;
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context_ = 0;
  std::unique_ptr<render::SceneRenderer> renderer_;
  render::ViewOptions view_;
  render::ColumnTop column_;
  render::SceneLayout layout_;
  Snapshot last_snapshot_;
  int width_ = 1280, height_ = 720;
  std::unique_ptr<Engine> state_engine_;
};

}  // namespace vp::web

EMSCRIPTEN_BINDINGS(vibropiston) {
  using vp::web::Demo;
  emscripten::class_<Demo>("Demo")
      .constructor<>()
      .function("open_canvas", &Demo::open_canvas)
      .function("resize", &Demo::resize)
      .function("frame", &Demo::frame)
      .function("set", &Demo::set)
      .function("preset", &Demo::preset)
      .function("set_view", &Demo::set_view)
      .function("set_closeup_zoom", &Demo::set_closeup_zoom)
      .function("reset", &Demo::reset)
      .function("reseed", &Demo::reseed)
      .function("readouts", &Demo::readouts)
      .function("layout", &Demo::layout)
      .function("load_state", &Demo::load_state)
      .function("advance_state", &Demo::advance_state)
      .function("draw_state", &Demo::draw_state)
      .function("engine_rate", &Demo::engine_rate);
  emscripten::function("slider_keys", emscripten::optional_override([] {
                         std::string keys;
                         for (const auto& k : vp::LiveSimulation::slider_keys()) keys += (keys.empty() ? "" : ",") + k;
                         return keys;
                       }));
  emscripten::function("preset_names", emscripten::optional_override([] {
                         std::string names;
                         for (const auto& n : vp::live_preset_names()) names += (names.empty() ? "" : ",") + n;
                         return names;
                       }));
  emscripten::function("preset_description", emscripten::optional_override([](const std::string& name) {
                         try {
                           return vp::live_preset_description(name);
                         } catch (const std::exception& e) {
                           return std::string(e.what());
                         }
                       }));
}

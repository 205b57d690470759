// The page's native half: the shared live simulation (core/measure/live) and the shared scene
// renderer (render/scene_renderer) behind one small class that the page's JavaScript drives
// through embind (web/demo.cpp binds it). The page owns the pace (requestAnimationFrame), the
// controls and the charts; everything that decides what the numbers mean lives in
// LiveSimulation, as for `view`. Test hooks are not here: tests/web/demo_test_hooks.cpp, in
// the test build of the module only.
#pragma once

#include <emscripten/html5.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/engine/format.hpp"
#include "core/measure/frame.hpp"
#include "core/measure/lessons.hpp"
#include "core/measure/live.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/live_manifest.hpp"
#include "core/measure/live_readouts.hpp"
#include "core/measure/run_output.hpp"
#include "render/column_view.hpp"
#include "render/scene_renderer.hpp"

namespace vp::web {

// `f`, and "" or the one-line message of what it threw.
template <class F>
std::string guarded(F&& f) {
  try {
    f();
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

namespace detail {

inline const char* kCanvas = "#scene";

// The pixel rectangle of a view, for the page's tests: where the renderer put it.
inline nlohmann::json placement_json(const render::ViewPlacement& v) {
  return {
      {"shown", v.shown}, {"x", v.rect.x}, {"y", v.rect.y}, {"w", v.rect.w}, {"h", v.rect.h},
      {"x0", v.x0},       {"x1", v.x1},    {"z0", v.z0},    {"z1", v.z1},    {"pixels_per_unit", v.pixels_per_unit}};
}

}  // namespace detail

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
    context_ = emscripten_webgl_create_context(detail::kCanvas, &attributes);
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
    emscripten_set_canvas_element_size(detail::kCanvas, width_, height_);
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

  // A scene key as text (the URL's), the scene table's check: a fresh start of the new scene.
  std::string set_scene(const std::string& key, const std::string& text) {
    return guarded([&] {
      SceneParams s = live_.scene();
      set_scene_key(s, key, text);
      live_.apply(s);
      column_.reset();
    });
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
  // `seed` as the scene table checks it (a whole number in its range).
  std::string reseed(double seed) {
    return guarded([&] {
      SceneParams s = live_.scene();
      set_scene_key(s, "seed", format_number(seed));
      live_.reseed(s.seed);
      column_.reset();
    });
  }

  // The lessons (core/measure/lessons.hpp): lesson and step 1-based, as the URL has them;
  // "" or the one-line message (a bad number names the allowed range).
  std::string lesson_start(double lesson, double step) {
    return guarded([&] {
      const auto whole = [](double v, const char* what) {
        if (!(v >= 1 && v <= 1e6 && v == std::floor(v)))
          throw InputError(std::string(what) + " must be a whole number from 1 (got " + format_number(v) + ")");
        return static_cast<int>(v) - 1;
      };
      lessons_.start(live_, whole(lesson, "lesson"), whole(step, "step"));
      column_.reset();
    });
  }
  // A lesson a teacher wrote (its JSON text and its file's name): started from step 1.
  // {"lesson": lesson_json} or {"error": the one-line message naming the lesson, step and field}.
  std::string lesson_load(const std::string& json_text, const std::string& name) {
    nlohmann::json out;
    const std::string error = guarded([&] {
      const Lesson lesson = parse_lesson(json_text, name);
      lessons_.start(live_, lesson, 0);
      column_.reset();
      out["lesson"] = lesson_json(lesson);
    });
    if (!error.empty()) out = {{"error", error}};
    return out.dump();
  }
  void lesson_next() {
    lessons_.next(live_);
    column_.reset();
  }
  void lesson_back() {
    lessons_.back(live_);
    column_.reset();
  }
  void lesson_stop() { lessons_.stop(); }
  // The step being played (null when none): lessons.hpp's status.
  std::string lesson_status() { return lessons_.active() ? lesson_status_json(lessons_.status(live_)).dump() : "null"; }

  // The readouts as the movie's overlay has them (core/measure/live_readouts.hpp).
  std::string readouts() const { return live_readouts(live_).dump(); }
  // Where the last frame put things (pixels, origin top left), for the page's own tests.
  std::string layout() const {
    const Snapshot& s = last_snapshot_;
    nlohmann::json j;
    j["mode"] = render::view_mode_name(layout_.mode);
    j["stretched"] = detail::placement_json(layout_.stretched);
    j["column"] = detail::placement_json(layout_.column);
    j["closeup"] = detail::placement_json(layout_.closeup);
    j["piston_z"] = s.piston_z;
    j["column_top"] = column_top_;  // the whole-column views' height (their scale)
    j["L"] = finite_or_null(s.L);
    nlohmann::json disks = nlohmann::json::array();
    for (std::size_t i = 0; i < s.x.size() && i < 64; ++i) disks.push_back({s.x[i], s.z[i]});
    j["disks"] = disks;
    j["diameter"] = s.scene.diameter;
    j["width"] = s.scene.width;
    return j.dump();
  }

  // Draws a still (a snapshot without statistics) into the canvas at width x height, in the
  // view `mode`; "" or why not. (The test hooks draw native states through it.)
  std::string draw_still(const Snapshot& still, int width, int height, const std::string& mode) {
    if (!renderer_) return "no canvas";
    return guarded([&] {
      resize(width, height);
      render::ViewOptions options;
      options.mode = render::view_mode_named(mode, "mode");
      render::ColumnTop top;
      last_snapshot_ = still;
      layout_ = renderer_->draw(still, {0, 0, width_, height_}, options, top.update(still, false), width_, height_);
    });
  }

 private:
  void draw(bool moving) {
    if (!renderer_) return;
    last_snapshot_ = live_.snapshot();
    column_top_ = column_.update(last_snapshot_, moving);
    layout_ = renderer_->draw(last_snapshot_, {0, 0, width_, height_}, view_, column_top_, width_, height_);
  }

  LiveSimulation live_;
  LessonPlayer lessons_;
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context_ = 0;
  std::unique_ptr<render::SceneRenderer> renderer_;
  render::ViewOptions view_;
  render::ColumnTop column_;
  render::SceneLayout layout_;
  double column_top_ = 0;
  Snapshot last_snapshot_;
  int width_ = 1280, height_ = 720;
};

}  // namespace vp::web

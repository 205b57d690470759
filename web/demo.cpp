// The page's module: the Demo class and the controls' tables, bound for JavaScript.
#include "web/demo.hpp"

#include <emscripten/bind.h>

EMSCRIPTEN_BINDINGS(vibropiston) {
  using vp::web::Demo;
  emscripten::class_<Demo>("Demo")
      .constructor<>()
      .function("open_canvas", &Demo::open_canvas)
      .function("resize", &Demo::resize)
      .function("frame", &Demo::frame)
      .function("set", &Demo::set)
      .function("preset", &Demo::preset)
      .function("set_scene", &Demo::set_scene)
      .function("set_view", &Demo::set_view)
      .function("set_closeup_zoom", &Demo::set_closeup_zoom)
      .function("reset", &Demo::reset)
      .function("reseed", &Demo::reseed)
      .function("readouts", &Demo::readouts)
      .function("lesson_start", &Demo::lesson_start)
      .function("lesson_load", &Demo::lesson_load)
      .function("lesson_next", &Demo::lesson_next)
      .function("lesson_back", &Demo::lesson_back)
      .function("lesson_stop", &Demo::lesson_stop)
      .function("lesson_status", &Demo::lesson_status)
      .function("layout", &Demo::layout);
  // The page's manifest (core/measure/live_manifest.hpp): the controls', readouts' and
  // lessons' tables and the views, from which the page builds its controls, help and URL keys.
  emscripten::function("controls", emscripten::optional_override([] {
                         std::vector<std::string> views;
                         for (vp::render::ViewMode m : vp::render::kViewModes)
                           views.push_back(vp::render::view_mode_name(m));
                         return vp::live_manifest(views).dump();
                       }));
}

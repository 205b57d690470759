// `vibropiston view`: the interactive viewer for teaching demos. An SDL2 window shows frames
// drawn by the offscreen renderer; Dear ImGui controls (fed by the window's mouse) act on the
// running simulation; keyboard shortcuts and scripted input drive the same actions.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/cli.hpp"
#include "app/failure.hpp"
#include "app/viewer_script.hpp"
#include "core/engine/scene.hpp"

#ifdef VIBROPISTON_HAVE_VIEWER
#include "app/viewer.hpp"
#endif

namespace vp::cli {

void add_view(CLI::App& app, ViewArgs& args) {
  auto* view =
      app.add_subcommand("view", "Interactive viewer: live controls over a running simulation (needs a display)");
  add_scene_options(view, args.scene);
  view->add_option("--size", args.size, "Window size WxH")->capture_default_str();
  view->add_option("--script", args.script, "Scripted input: lines 'at FRAME ACTION [ARGS]'");
  view->add_option("--exit-after-frames", args.exit_after_frames, "Quit after this many frames (0: never)")
      ->check(CLI::Range(0ull, 1000000000ull));
  view->add_option("--tau-per-second", args.tau_per_second, "Simulation speed: collisions per particle per second")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str()
      ->each([&args](const std::string&) { args.tau_per_second_given = true; });
  view->add_option("--lesson", args.lesson,
                   "Play a guided lesson: a built-in one's number (1-based; assets/lessons) or a lesson file "
                   "(docs/LESSONS.md); Right / Left step it");
  view->add_option("--step", args.lesson_step, "The lesson's first step (1-based)")->check(CLI::Range(1, 1000));
  view->add_option("--lesson-autoplay", args.lesson_autoplay,
                   "Move to the next step by itself, this many seconds after a step's answer shows (kiosks, tests)")
      ->check(CLI::Range(0.0, 3600.0));
  view->add_option("--layout-file", args.layout_file, "Write the controls' screen rectangles here as JSON (tests)");
  view->add_option("--readouts-log", args.readouts_log,
                   "Append the panel's readouts here, one JSON line a frame (core/measure/live_readouts.hpp)");
  view->add_option(
      "--readouts-csv", args.readouts_csv,
      "Write the readouts' time series here as CSV, a row whenever the time moves (the page's Download data)");
  view->add_flag("--validate", args.validate,
                 "Check the engine's invariants after every frame; exit 3 if one fails (tests)");
}

#ifndef VIBROPISTON_HAVE_VIEWER
int do_view(const ViewArgs&) {
  return missing_from_build("viewer", "needs SDL2 and the renderer; use `vibropiston render` to make a movie");
}
#else

int do_view(const ViewArgs& args) {
  SceneParams scene;
  std::vector<ScriptAction> script;
  FrameSize size;
  try {
    scene = resolve_scene(args.scene, SceneParams{});
    if (!scene.has_piston()) throw InputError("key 'wall' = periodic: the viewer shows a piston scene");
    size = parse_size(args.size, {320, 240}, 8192);
    if (!args.script.empty())
      script = load_script(args.script, live_key_names(), live_preset_names(), viewer_settable_keys());
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  // No GL from SDL (all GL here is OSMesa's; a second Mesa through GLX would clash with it):
  // the software renderer, and a window framebuffer without acceleration.
  SDL_SetHint(SDL_HINT_RENDER_DRIVER, "software");
  SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
  // A real display only: SDL's dummy and offscreen drivers would "succeed" without one.
  SDL_SetHint(SDL_HINT_VIDEODRIVER, "x11,wayland");
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) {
    std::fprintf(stderr,
                 "vibropiston: error: no display for the viewer (DISPLAY is not set); use `vibropiston render` "
                 "to make a movie\n");
    return 2;
  }
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::fprintf(stderr,
                 "vibropiston: error: no display for the viewer (%s); use `vibropiston render` to make a movie\n",
                 SDL_GetError());
    return 2;
  }
  SDL_Window* window = SDL_CreateWindow("vibropiston", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, size.width,
                                        size.height, SDL_WINDOW_RESIZABLE);
  SDL_Renderer* sdl = window ? SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE) : nullptr;
  if (!sdl) {
    std::fprintf(stderr, "vibropiston: error: cannot open a window (%s); use `vibropiston render` to make a movie\n",
                 SDL_GetError());
    SDL_Quit();
    return 2;
  }
  int code = 0;
  try {
    Viewer viewer(args, scene, std::move(script), sdl, size);
    std::cout << "view: " << viewer.run() << " frames\n";
  } catch (...) {
    code = report_failure(false);
  }
  SDL_DestroyRenderer(sdl);
  SDL_DestroyWindow(window);
  SDL_Quit();
  return code;
}
#endif

}  // namespace vp::cli

// `vibropiston view`: the interactive viewer for teaching demos. An SDL2 window shows frames
// drawn by the offscreen renderer; Dear ImGui controls (fed by the window's mouse) act on the
// running simulation; keyboard shortcuts and scripted input drive the same actions.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli.hpp"
#include "app/failure.hpp"
#include "app/viewer_script.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/engine/engine.hpp"
#include "core/measure/live.hpp"
#include "core/engine/scene.hpp"

#ifdef VIBROPISTON_HAVE_VIEWER
#include <SDL.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_writer.hpp"
#endif

namespace vp::cli {

void add_view(CLI::App& app, ViewArgs& args) {
  auto* view = app.add_subcommand("view", "Interactive viewer: live controls over a running simulation (needs a display)");
  view->add_option("--scene", args.scene_file, "Scene file (flat TOML keys)");
  view->add_option("--set", args.sets, "Override a scene key: --set KEY=VALUE (repeatable)")->take_all();
  view->add_option("--size", args.size, "Window size WxH")->capture_default_str();
  view->add_option("--script", args.script, "Scripted input: lines 'at FRAME ACTION [ARGS]'");
  view->add_option("--exit-after-frames", args.exit_after_frames, "Quit after this many frames (0: never)")
      ->check(CLI::Range(0ull, 1000000000ull));
  view->add_option("--tau-per-second", args.tau_per_second, "Simulation speed: collisions per particle per second")
      ->check(CLI::Range(1e-3, 1e6))->capture_default_str();
  view->add_option("--layout-file", args.layout_file, "Write the controls' screen rectangles here as JSON (tests)");
  view->add_flag("--validate", args.validate, "Check the engine's invariants after every frame; exit 3 if one fails (tests)");
}

#ifndef VIBROPISTON_HAVE_VIEWER
int do_view(const ViewArgs&) {
  std::fprintf(stderr, "vibropiston: error: this build has no viewer (needs SDL2 and the renderer); use `vibropiston render` "
                       "to make a movie\n");
  return 2;
}
#else

// (Only with the viewer: without it these would be unused.)
namespace {

const std::vector<std::string> kKeyNames = {"space", "s", "r", "n", "l", "v", "h", "p", "m", "plus", "minus", "q", "escape"};
const std::vector<std::string> kPresetNames = {"default", "light", "heavy", "dense", "equilibrium"};

SceneParams preset(const std::string& name, const SceneParams& base) {
  SceneParams s = base;
  const SceneParams d;
  s.alpha = d.alpha;
  s.alpha_p = d.alpha_p;
  s.mass_ratio = d.mass_ratio;
  s.wall = d.wall;
  s.v_wall = d.v_wall;
  s.gravity = d.gravity;
  if (name == "light") s.mass_ratio = 30;           // the research's first figure: M/m 30, 75, 150
  else if (name == "heavy") s.mass_ratio = 150;
  else if (name == "dense") s.v_wall = 4;           // reads well at full view
  else if (name == "equilibrium") {                 // thermal wall, elastic: equipartition restored
    s.wall = WallKind::thermal;
    s.wall_temperature = 30;
    s.alpha = s.alpha_p = 1;
  }
  return s;
}

std::vector<std::string> settable_keys() {
  auto keys = LiveSimulation::slider_keys();
  keys.push_back("tau_per_second");
  return keys;
}

}  // namespace

namespace {

struct Graphics {
  std::unique_ptr<render::OffscreenContext> context;
  std::unique_ptr<render::SceneRenderer> scene;
  std::unique_ptr<render::Overlay> overlay;
  SDL_Texture* texture = nullptr;
  int width = 0, height = 0;
};

void make_graphics(Graphics& g, SDL_Renderer* sdl, int w, int h) {
  g.overlay.reset();
  g.scene.reset();
  g.context.reset();
  if (g.texture) SDL_DestroyTexture(g.texture);
  g.width = w;
  g.height = h;
  g.context = std::make_unique<render::OffscreenContext>(w, h);
  g.scene = std::make_unique<render::SceneRenderer>();
  render::OverlayOptions oo;
  oo.font_scale = std::max(1.0, h / 720.0);
  g.overlay = std::make_unique<render::Overlay>(w, h, oo);
  g.texture = SDL_CreateTexture(sdl, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, w, h);
  if (!g.texture) throw render::RenderError(std::string("SDL_CreateTexture: ") + SDL_GetError());
}

struct ViewerState {
  bool paused = false;
  bool step_once = false;
  bool quit = false;
  bool help = true;
  bool log_histogram = false;
  render::ViewOptions view;
  double tau_per_second = 50;
  std::string message;  // shown in the controls (errors, saved files)
  std::unique_ptr<render::VideoWriter> recording;
  std::string recording_path;
  int screenshots = 0;
};

}  // namespace

int do_view(const ViewArgs& args) {
  SceneParams scene;
  std::vector<ScriptAction> script;
  int width = 1280, height = 720;
  try {
    scene = resolve_scene(args.scene_file, args.sets, SceneParams{});
    if (!scene.has_piston()) throw InputError("key 'wall' = periodic: the viewer shows a piston scene");
    const auto x = args.size.find('x');
    if (x == std::string::npos) throw InputError("--size '" + args.size + "': expected WxH");
    width = std::stoi(args.size.substr(0, x));
    height = std::stoi(args.size.substr(x + 1));
    if (width < 320 || height < 240 || width > 8192 || height > 8192)
      throw InputError("--size '" + args.size + "': width in [320, 8192], height in [240, 8192]");
    if (!args.script.empty()) script = load_script(args.script, kKeyNames, kPresetNames, settable_keys());
  } catch (const std::invalid_argument&) {
    std::fprintf(stderr, "vibropiston: error: --size '%s': expected WxH\n", args.size.c_str());
    return 2;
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
    std::fprintf(stderr, "vibropiston: error: no display for the viewer (DISPLAY is not set); use `vibropiston render` "
                         "to make a movie\n");
    return 2;
  }
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::fprintf(stderr, "vibropiston: error: no display for the viewer (%s); use `vibropiston render` to make a movie\n",
                 SDL_GetError());
    return 2;
  }
  SDL_Window* window = SDL_CreateWindow("vibropiston", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height,
                                        SDL_WINDOW_RESIZABLE);
  SDL_Renderer* sdl = window ? SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE) : nullptr;
  if (!sdl) {
    std::fprintf(stderr, "vibropiston: error: cannot open a window (%s); use `vibropiston render` to make a movie\n",
                 SDL_GetError());
    SDL_Quit();
    return 2;
  }
  int code = 0;
  try {
    LiveSimulation live(scene);
    ViewerState st;
    st.tau_per_second = args.tau_per_second;
    Graphics g;
    make_graphics(g, sdl, width, height);
    render::PanelHistory history;
    render::Image image;
    nlohmann::json layout;
    std::size_t next_action = 0;
    std::uint64_t frame = 0;
    bool left = false, right = false, release_left = false, release_right = false;
    float wheel = 0;
    int drag_x = 0, drag_y = 0;
    bool dragging = false;
    auto last = std::chrono::steady_clock::now();
    double fps_shown = 0;

    auto screenshot = [&](const std::string& path) {
      render::write_png(path, image);
      st.message = "saved " + path;
    };
    auto toggle_recording = [&] {
      if (st.recording) {
        st.recording->finish();
        st.message = "recorded " + st.recording_path;
        st.recording.reset();
        return;
      }
      render::VideoOptions vo;
      vo.width = g.width & ~1;
      vo.height = g.height & ~1;
      vo.fps = 60;
      char name[64];
      std::snprintf(name, sizeof name, "vibropiston_%06llu.mp4", static_cast<unsigned long long>(frame));
      st.recording_path = name;
      st.recording = std::make_unique<render::VideoWriter>(name, vo);
      st.message = "recording " + st.recording_path;
    };
    auto apply_set = [&](const std::string& key, double value) {
      if (key == "tau_per_second") {
        st.tau_per_second = std::clamp(value, 1e-3, 1e6);
        return;
      }
      live.set(key, value);
      history.restart_tau = live.restart_tau();
    };
    auto press = [&](const std::string& key) {
      if (key == "space") st.paused = !st.paused;
      else if (key == "s") {
        st.paused = true;
        st.step_once = true;
      } else if (key == "r") {
        live.reset();
        history = {};
      } else if (key == "n") {
        live.reseed(live.scene().seed + 1);
        history = {};
      } else if (key == "l") st.log_histogram = !st.log_histogram;
      else if (key == "v")
        st.view.mode = st.view.mode == render::ViewMode::both      ? render::ViewMode::column
                       : st.view.mode == render::ViewMode::column ? render::ViewMode::closeup
                                                                   : render::ViewMode::both;
      else if (key == "h") st.help = !st.help;
      else if (key == "p") {
        char name[64];
        std::snprintf(name, sizeof name, "vibropiston_%03d.png", ++st.screenshots);
        screenshot(name);
      } else if (key == "m") toggle_recording();
      else if (key == "plus") st.tau_per_second *= 1.5;
      else if (key == "minus") st.tau_per_second /= 1.5;
      else if (key == "q" || key == "escape") st.quit = true;
    };
    auto run_action = [&](const ScriptAction& a) {
      if (a.action == "key") press(a.args[0]);
      else if (a.action == "set") apply_set(a.args[0], std::stod(a.args[1]));
      else if (a.action == "preset") {
        live.apply(preset(a.args[0], live.scene()));
        history.restart_tau = live.restart_tau();
      } else if (a.action == "pause") st.paused = true;
      else if (a.action == "resume") st.paused = false;
      else if (a.action == "step") {
        st.paused = true;
        st.step_once = true;
      } else if (a.action == "screenshot") screenshot(a.args[0]);
      else if (a.action == "quit") st.quit = true;
    };

    while (!st.quit) {
      // ---- input
      wheel = 0;
      if (release_left) left = release_left = false;
      if (release_right) right = release_right = false;
      SDL_Event ev;
      while (SDL_PollEvent(&ev)) {
        switch (ev.type) {
          case SDL_QUIT: st.quit = true; break;
          case SDL_WINDOWEVENT:
            if (ev.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && ev.window.data1 >= 64 && ev.window.data2 >= 64)
              make_graphics(g, sdl, ev.window.data1, ev.window.data2);
            break;
          case SDL_MOUSEBUTTONDOWN:
            if (ev.button.button == SDL_BUTTON_LEFT) left = true;
            if (ev.button.button == SDL_BUTTON_RIGHT) right = true;
            drag_x = ev.button.x;
            drag_y = ev.button.y;
            dragging = !g.overlay->wants_mouse();
            break;
          case SDL_MOUSEBUTTONUP:
            // a press and release within one frame still reaches ImGui as a click
            if (ev.button.button == SDL_BUTTON_LEFT) release_left = true;
            if (ev.button.button == SDL_BUTTON_RIGHT) release_right = true;
            dragging = false;
            break;
          case SDL_MOUSEMOTION:
            if (dragging && (ev.motion.state & (SDL_BUTTON_LMASK | SDL_BUTTON_RMASK))) {
              // pan the close-up: one pixel moves the window by one pixel's worth of world
              const double ppu = g.width / (live.scene().width / std::max(st.view.closeup_zoom, 1e-3)) * 0.5;
              st.view.pan_x -= (ev.motion.x - drag_x) / ppu;
              st.view.pan_z += (ev.motion.y - drag_y) / ppu;
              drag_x = ev.motion.x;
              drag_y = ev.motion.y;
            }
            break;
          case SDL_MOUSEWHEEL:
            wheel += static_cast<float>(ev.wheel.y);
            if (!g.overlay->wants_mouse())
              st.view.closeup_zoom = std::clamp(st.view.closeup_zoom * std::pow(1.25, ev.wheel.y), 1.0, 100.0);
            break;
          case SDL_KEYDOWN: {
            const SDL_Keycode k = ev.key.keysym.sym;
            if (k == SDLK_SPACE) press("space");
            else if (k == SDLK_ESCAPE) press("escape");
            else if (k == SDLK_PLUS || k == SDLK_EQUALS || k == SDLK_KP_PLUS) press("plus");
            else if (k == SDLK_MINUS || k == SDLK_KP_MINUS) press("minus");
            else if (k >= SDLK_a && k <= SDLK_z) {
              const std::string name(1, static_cast<char>(k));
              if (std::find(kKeyNames.begin(), kKeyNames.end(), name) != kKeyNames.end()) press(name);
            }
            break;
          }
          default: break;
        }
      }
      int mx = 0, my = 0;
      SDL_GetMouseState(&mx, &my);
      g.overlay->mouse(static_cast<float>(mx), static_cast<float>(my), left, right, wheel);
      while (next_action < script.size() && script[next_action].frame <= frame) run_action(script[next_action++]);
      if (st.quit) break;

      // ---- simulation: 1/60 s of simulated progress per frame (deterministic scripts)
      if (!st.paused || st.step_once) {
        try {
          live.advance(st.tau_per_second / 60);
        } catch (const EngineError& e) {
          st.paused = true;
          st.message = std::string("engine stopped: ") + e.what() + " (reset with r, or set tc)";
          live.reset();
          history = {};
        }
        st.step_once = false;
      }
      if (args.validate) live.engine().validate();  // throws EngineError: exit 3
      const Snapshot snap = live.snapshot();
      if (history.tau.empty() || snap.tau > history.tau.back()) history.add(snap);

      // ---- draw
      const int info_w = std::min(std::max(300, g.width * 2 / 5), g.width / 2);
      const render::PixelRect area{0, 0, g.width - info_w, g.height};
      double column_top = std::max(1.25 * snap.piston_z, std::isfinite(snap.L) ? snap.L + 6 * snap.sigma : 0.0);
      render::PanelOverlay po;
      po.snapshot = &snap;
      po.layout = g.scene->draw(snap, area, st.view, column_top, g.width, g.height);
      const int controls_h = std::min(g.height / 2, 330);
      po.info = {g.width - info_w, controls_h + 4, info_w - 4, g.height - controls_h - 8};
      po.history = &history;
      po.collisions_per_second = st.tau_per_second * snap.n / 2;
      po.rate_label = "collisions/s (simulated)";
      g.overlay->options().log_histogram = st.log_histogram;
      layout = nlohmann::json::object();
      auto remember = [&](const char* name) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        layout[name] = {a.x, a.y, b.x, b.y};
      };
      g.overlay->draw({po}, 1.0 / 60, [&] {
        ImGui::SetNextWindowPos(ImVec2(static_cast<float>(g.width - info_w), 4));
        ImGui::SetNextWindowSize(ImVec2(static_cast<float>(info_w - 4), static_cast<float>(controls_h)));
        ImGui::Begin("Controls", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                              ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
        if (ImGui::Button(st.paused ? "Resume (space)" : "Pause (space)")) st.paused = !st.paused;
        remember("pause");
        ImGui::SameLine();
        if (ImGui::Button("Step (s)")) press("s");
        remember("step");
        ImGui::SameLine();
        if (ImGui::Button("Reset (r)")) press("r");
        remember("reset");
        ImGui::SameLine();
        if (ImGui::Button("Reseed (n)")) press("n");
        remember("reseed");
        if (st.paused) {
          ImGui::SameLine();
          ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "PAUSED");
        }
        float speed = static_cast<float>(st.tau_per_second);
        if (ImGui::SliderFloat("tau per second", &speed, 1, 2000, "%.3g", ImGuiSliderFlags_Logarithmic))
          st.tau_per_second = speed;
        remember("speed");
        const SceneParams& sp = live.scene();
        auto slider = [&](const char* label, const char* key, double value, float lo, float hi, bool logarithmic) {
          float v = static_cast<float>(value);
          ImGui::SliderFloat(label, &v, lo, hi, "%.4g", logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
          remember(key);
          if (ImGui::IsItemDeactivatedAfterEdit()) apply_set(key, v);
        };
        slider("alpha", "alpha", sp.alpha, 0.5f, 1.0f, false);
        slider("alpha_P", "alpha_p", sp.alpha_p, 0.5f, 1.0f, false);
        slider("M/m", "mass_ratio", sp.mass_ratio, 1.0f, 1000.0f, true);
        if (sp.wall == WallKind::sawtooth) slider("v_W", "v_wall", sp.v_wall, 1.0f, 200.0f, true);
        slider("gravity", "gravity", sp.gravity, 0.1f, 10.0f, true);
        ImGui::Text("preset:");
        for (const auto& name : kPresetNames) {
          ImGui::SameLine();
          if (ImGui::SmallButton(name.c_str())) {
            live.apply(preset(name, live.scene()));
            history.restart_tau = live.restart_tau();
          }
          remember(("preset_" + name).c_str());
        }
        int mode = static_cast<int>(st.view.mode);
        ImGui::RadioButton("column", &mode, 0);
        ImGui::SameLine();
        ImGui::RadioButton("close-up", &mode, 1);
        ImGui::SameLine();
        ImGui::RadioButton("both (v)", &mode, 2);
        st.view.mode = static_cast<render::ViewMode>(mode);
        ImGui::SameLine();
        ImGui::Checkbox("log P (l)", &st.log_histogram);
        remember("log");
        if (ImGui::Button(st.recording ? "Stop recording (m)" : "Record MP4 (m)")) toggle_recording();
        remember("record");
        ImGui::SameLine();
        if (ImGui::Button("Screenshot (p)")) press("p");
        remember("screenshot");
        const LiveSegment seg = live.current();
        const double teff = live.effective_temperature();
        ImGui::Text("T_P %.4g  T_L %.4g  T_eff so far %s", seg.T_P, seg.T_L,
                    std::isfinite(teff) ? std::to_string(teff).c_str() : "-- (change M/m)");
        ImGui::Text("%.0f frames/s   %s", fps_shown, st.message.c_str());
        ImGui::End();
        if (st.help) {
          ImGui::SetNextWindowPos(ImVec2(static_cast<float>(area.w) * 0.35f, 12), ImGuiCond_Always);
          ImGui::Begin("Help (h)", &st.help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
          ImGui::Text("space  pause / resume        s  single step");
          ImGui::Text("r  reset     n  reseed       +/-  faster / slower");
          ImGui::Text("v  cycle views               l  log-scale histogram");
          ImGui::Text("p  screenshot (PNG)          m  start / stop MP4");
          ImGui::Text("wheel  zoom the close-up     drag  pan it");
          ImGui::Text("h  this help                 q / Esc  quit");
          ImGui::Text("Sliders restart the statistics (orange mark in Z*(tau)).");
          ImGui::End();
        }
      });
      image.width = g.width;
      image.height = g.height;
      g.context->read_rgb(image.rgb);
      if (st.recording) {
        render::Image even = image;
        if (g.width % 2 || g.height % 2) {
          even.width = g.width & ~1;
          even.height = g.height & ~1;
          even.rgb.resize(static_cast<std::size_t>(even.width) * even.height * 3);
          for (int y = 0; y < even.height; ++y)
            std::copy_n(image.rgb.begin() + static_cast<std::ptrdiff_t>(y) * g.width * 3, even.width * 3,
                        even.rgb.begin() + static_cast<std::ptrdiff_t>(y) * even.width * 3);
        }
        st.recording->push(std::move(even));
      }
      SDL_UpdateTexture(g.texture, nullptr, image.rgb.data(), g.width * 3);
      SDL_RenderClear(sdl);
      SDL_RenderCopy(sdl, g.texture, nullptr, nullptr);
      SDL_RenderPresent(sdl);
      if (!args.layout_file.empty() && (frame < 3 || frame % 30 == 0)) {
        layout["frame"] = frame;
        layout["window"] = {g.width, g.height};
        write_file_atomic(args.layout_file, layout.dump() + "\n");
      }
      ++frame;
      if (args.exit_after_frames && frame >= args.exit_after_frames) st.quit = true;
      // pace at 60 frames/s at most
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      if (dt < 1.0 / 60) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / 60 - dt));
      const auto after = std::chrono::steady_clock::now();
      const double frame_dt = std::chrono::duration<double>(after - last).count();
      fps_shown = fps_shown > 0 ? 0.95 * fps_shown + 0.05 / frame_dt : 1 / frame_dt;
      last = after;
    }
    if (st.recording) st.recording->finish();
    std::cout << "view: " << frame << " frames\n";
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

// The interactive viewer's window loop (SDL2 builds only): each frame takes the window's
// input and the script's actions, advances the live simulation by 1/60 s of its pace, draws
// the frame offscreen (scene, overlay, controls) and shows it. Every key, button and help line
// comes from the action table of core/measure/live_controls.hpp.
#pragma once

#include <SDL.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/viewer_script.hpp"
#include "core/measure/lessons.hpp"
#include "core/measure/live.hpp"
#include "core/measure/live_controls.hpp"
#include "render/column_view.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "render/panel_layout.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_writer.hpp"

namespace vp::cli {

// The live scene's settable keys for scripts: the sliders and tau_per_second.
std::vector<std::string> viewer_settable_keys();

class Viewer {
 public:
  Viewer(const ViewArgs& args, const SceneParams& scene, std::vector<ScriptAction> script, SDL_Renderer* sdl,
         FrameSize size);
  ~Viewer();
  // Runs until quit (window closed, q, Esc, the script, --exit-after-frames); returns the
  // number of frames shown. Throws EngineError when --validate finds a broken invariant.
  std::uint64_t run();

 private:
  struct Graphics {  // the offscreen frame and its window texture, remade on a resize
    std::unique_ptr<render::OffscreenContext> context;
    std::unique_ptr<render::SceneRenderer> scene;
    std::unique_ptr<render::Overlay> overlay;
    SDL_Texture* texture = nullptr;
    int width = 0, height = 0;
  };
  struct Mouse {
    bool left = false, right = false, release_left = false, release_right = false;
    float wheel = 0;
    int drag_x = 0, drag_y = 0;
    bool dragging = false;
  };

  void make_graphics(int width, int height);
  void poll_input();
  void on_mouse_motion(const SDL_MouseMotionEvent& motion);
  void on_key(SDL_Keycode key);
  void perform(LiveCommand command);
  void describe();  // the readouts as one line of text on stdout (the d key)
  void run_script();
  void set_value(const std::string& key, double value);
  void apply_preset(const std::string& name);
  void advance_simulation();
  void draw_frame(const Snapshot& snap);
  void draw_controls(const render::PanelLayout& panel);
  void draw_help(const render::PanelLayout& panel);
  void draw_lesson(const render::PanelLayout& panel);
  void begin_lesson_step();
  void autoplay_lesson();
  void button(const LiveAction& action, bool on);
  void remember(const std::string& name);
  void show_and_record();
  void save_screenshot(const std::string& path);
  void toggle_recording();
  void write_layout();
  void pace();

  const ViewArgs& args_;
  SDL_Renderer* sdl_;
  std::vector<ScriptAction> script_;
  std::size_t next_action_ = 0;
  LiveSimulation live_;
  LessonPlayer lessons_;
  LessonStatus lesson_status_;            // the step being played (while one is active), this frame's
  std::uint64_t lesson_done_frames_ = 0;  // frames since the step's answer showed (autoplay)
  std::ofstream readouts_log_;
  std::ofstream readouts_csv_;
  double csv_tau_ = -1;             // the last row's time
  std::string preset_ = "default";  // the last preset applied (its paragraph is in the help)
  Graphics g_;
  Mouse mouse_;
  render::PanelHistory history_;
  render::ViewOptions view_;
  render::Image image_;
  nlohmann::json layout_;  // the controls' rectangles (--layout-file)
  std::uint64_t frame_ = 0;
  bool paused_ = false, step_once_ = false, quit_ = false, help_ = false, log_histogram_ = false;
  double tau_per_second_ = 50;  // simulation speed
  // Top of the whole-column view: at once above a rising piston, slowly (6% a second of
  // running) down to a falling one, so a piston that sinks is seen sinking.
  render::ColumnTop column_top_;
  std::string message_;  // shown in the controls (errors, saved files)
  std::unique_ptr<render::VideoWriter> recording_;
  std::string recording_path_;
  int screenshots_ = 0;
  double fps_shown_ = 0;
  std::chrono::steady_clock::time_point last_frame_ = std::chrono::steady_clock::now();
};

}  // namespace vp::cli

#include "app/viewer.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "core/engine/format.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/live_readouts.hpp"
#include "core/measure/readouts.hpp"

namespace vp::cli {

namespace {

constexpr double kFramesPerSecond = 60;  // frames shown per second at most; also the pace of the simulation
constexpr int kMinInfoWidth = 300;       // pixels of the controls and readouts column
constexpr int kMaxControlsHeight = 330;

// The name of a key in the action table (core/measure/live_controls.hpp), or "".
std::string key_name(SDL_Keycode k) {
  if (k == SDLK_SPACE) return "space";
  if (k == SDLK_ESCAPE) return "escape";
  if (k == SDLK_PLUS || k == SDLK_EQUALS || k == SDLK_KP_PLUS) return "plus";
  if (k == SDLK_MINUS || k == SDLK_KP_MINUS) return "minus";
  if (k == SDLK_RIGHT) return "right";
  if (k == SDLK_LEFT) return "left";
  if (k >= SDLK_a && k <= SDLK_z) return std::string(1, static_cast<char>(k));
  return "";
}

}  // namespace

std::vector<std::string> viewer_settable_keys() {
  std::vector<std::string> keys;
  for (const auto& slider : live_sliders()) keys.push_back(slider.key);
  keys.push_back("tau_per_second");
  return keys;
}

Viewer::Viewer(const ViewArgs& args, const SceneParams& scene, std::vector<ScriptAction> script, SDL_Renderer* sdl,
               FrameSize size)
    : args_(args), sdl_(sdl), script_(std::move(script)), live_(scene), tau_per_second_(args.tau_per_second) {
  make_graphics(size.width, size.height);
  if (!args.readouts_log.empty()) {
    readouts_log_.open(args.readouts_log, std::ios::trunc);
    if (!readouts_log_) throw OutputError("--readouts-log: cannot write '" + args.readouts_log + "'");
  }
  if (!args.readouts_csv.empty()) {
    readouts_csv_.open(args.readouts_csv, std::ios::trunc);
    if (!readouts_csv_) throw OutputError("--readouts-csv: cannot write '" + args.readouts_csv + "'");
    readouts_csv_ << readouts_csv_header();
  }
  if (!args.lesson.empty()) {  // (InputError naming the range, or the file, step and field)
    if (args.lesson.find_first_not_of("0123456789") == std::string::npos)
      lessons_.start(live_, std::stoi(args.lesson) - 1, args.lesson_step - 1);
    else
      lessons_.start(live_, load_lesson_file(args.lesson), args.lesson_step - 1);
    begin_lesson_step();
  }
}

Viewer::~Viewer() {
  if (g_.texture) SDL_DestroyTexture(g_.texture);
}

std::uint64_t Viewer::run() {
  while (!quit_) {
    poll_input();
    run_script();
    if (quit_) break;
    advance_simulation();
    if (args_.validate) live_.engine().validate();  // throws EngineError: exit 3
    autoplay_lesson();  // (on the last frame's status: a done step is shown, and logged, once at least)
    if (lessons_.active()) lesson_status_ = lessons_.status(live_);
    const Snapshot snap = live_.snapshot();
    if (history_.tau.empty() || snap.tau > history_.tau.back()) history_.add(snap);
    draw_frame(snap);
    show_and_record();
    if (!args_.layout_file.empty() && (frame_ < 3 || frame_ % 30 == 0)) write_layout();
    if (readouts_log_.is_open()) {
      nlohmann::json line = live_readouts(live_);
      line["frame"] = frame_;
      line["column_top"] = column_top_.top();  // the whole-column view's height (its scale)
      line["piston_z"] = snap.piston_z;
      if (lessons_.active()) line["lesson"] = lesson_status_json(lesson_status_);
      readouts_log_ << line.dump() << '\n' << std::flush;
    }
    if (readouts_csv_.is_open() && snap.tau != csv_tau_) {
      readouts_csv_ << readouts_csv_row(snap) << std::flush;
      csv_tau_ = snap.tau;
    }
    ++frame_;
    if (args_.exit_after_frames && frame_ >= args_.exit_after_frames) quit_ = true;
    pace();
  }
  if (recording_) recording_->finish();
  return frame_;
}

void Viewer::make_graphics(int width, int height) {
  g_.overlay.reset();
  g_.scene.reset();
  g_.context.reset();
  if (g_.texture) SDL_DestroyTexture(g_.texture);
  g_.width = width;
  g_.height = height;
  g_.context = std::make_unique<render::OffscreenContext>(width, height);
  g_.scene = std::make_unique<render::SceneRenderer>();
  render::OverlayOptions oo;
  oo.font_scale = std::max(1.0, height / 720.0);
  g_.overlay = std::make_unique<render::Overlay>(width, height, oo);
  g_.texture = SDL_CreateTexture(sdl_, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, width, height);
  if (!g_.texture) throw render::RenderError(std::string("SDL_CreateTexture: ") + SDL_GetError());
}

// ---- input ---------------------------------------------------------------------------

void Viewer::poll_input() {
  Mouse& m = mouse_;
  m.wheel = 0;
  if (m.release_left) m.left = m.release_left = false;
  if (m.release_right) m.right = m.release_right = false;
  SDL_Event ev;
  while (SDL_PollEvent(&ev)) {
    switch (ev.type) {
      case SDL_QUIT:
        quit_ = true;
        break;
      case SDL_WINDOWEVENT:
        if (ev.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && ev.window.data1 >= 64 && ev.window.data2 >= 64)
          make_graphics(ev.window.data1, ev.window.data2);
        break;
      case SDL_MOUSEBUTTONDOWN:
        if (ev.button.button == SDL_BUTTON_LEFT) m.left = true;
        if (ev.button.button == SDL_BUTTON_RIGHT) m.right = true;
        m.drag_x = ev.button.x;
        m.drag_y = ev.button.y;
        m.dragging = !g_.overlay->wants_mouse();
        break;
      case SDL_MOUSEBUTTONUP:
        // a press and release within one frame still reaches ImGui as a click
        if (ev.button.button == SDL_BUTTON_LEFT) m.release_left = true;
        if (ev.button.button == SDL_BUTTON_RIGHT) m.release_right = true;
        m.dragging = false;
        break;
      case SDL_MOUSEMOTION:
        on_mouse_motion(ev.motion);
        break;
      case SDL_MOUSEWHEEL:
        m.wheel += static_cast<float>(ev.wheel.y);
        if (!g_.overlay->wants_mouse())
          view_.closeup_zoom = std::clamp(view_.closeup_zoom * std::pow(1.25, ev.wheel.y), 1.0, 100.0);
        break;
      case SDL_KEYDOWN:
        on_key(ev.key.keysym.sym);
        break;
      default:
        break;
    }
  }
  int mx = 0, my = 0;
  SDL_GetMouseState(&mx, &my);
  g_.overlay->mouse(static_cast<float>(mx), static_cast<float>(my), m.left, m.right, m.wheel);
}

// Dragging pans the close-up: one pixel moves the window by one pixel's worth of world.
void Viewer::on_mouse_motion(const SDL_MouseMotionEvent& motion) {
  Mouse& m = mouse_;
  if (!m.dragging || !(motion.state & (SDL_BUTTON_LMASK | SDL_BUTTON_RMASK))) return;
  const double ppu = g_.width / (live_.scene().width / std::max(view_.closeup_zoom, 1e-3)) * 0.5;
  view_.pan_x -= (motion.x - m.drag_x) / ppu;
  view_.pan_z += (motion.y - m.drag_y) / ppu;
  m.drag_x = motion.x;
  m.drag_y = motion.y;
}

void Viewer::on_key(SDL_Keycode key) {
  if (const LiveAction* action = live_action(key_name(key))) perform(action->command);
}

void Viewer::perform(LiveCommand command) {
  switch (command) {
    case LiveCommand::toggle_pause:
      paused_ = !paused_;
      break;
    case LiveCommand::step:
      paused_ = true;
      step_once_ = true;
      break;
    case LiveCommand::reset:
      live_.reset();
      column_top_.reset();
      history_ = {};
      break;
    case LiveCommand::reseed:
      live_.reseed(live_.scene().seed + 1);
      column_top_.reset();
      history_ = {};
      break;
    case LiveCommand::cycle_view:
      view_.mode = render::next_view_mode(view_.mode);
      break;
    case LiveCommand::toggle_log_histogram:
      log_histogram_ = !log_histogram_;
      break;
    case LiveCommand::toggle_help:
      help_ = !help_;
      break;
    case LiveCommand::describe:  // (on the terminal, where a screen reader reads it: every readout as text)
      describe();
      break;
    case LiveCommand::screenshot: {
      char name[64];
      std::snprintf(name, sizeof name, "vibropiston_%03d.png", ++screenshots_);
      save_screenshot(name);
      break;
    }
    case LiveCommand::toggle_recording:
      toggle_recording();
      break;
    case LiveCommand::faster:
      tau_per_second_ = kLivePace.clamp(tau_per_second_ * kLivePace.step);
      break;
    case LiveCommand::slower:
      tau_per_second_ = kLivePace.clamp(tau_per_second_ / kLivePace.step);
      break;
    case LiveCommand::lesson_next:
      if (lessons_.active()) {
        lessons_.next(live_);
        begin_lesson_step();
      }
      break;
    case LiveCommand::lesson_back:
      if (lessons_.active()) {
        lessons_.back(live_);
        begin_lesson_step();
      }
      break;
    case LiveCommand::quit:
      quit_ = true;
      break;
  }
}

void Viewer::describe() {
  const Snapshot snap = live_.snapshot();
  const std::vector<ReadoutValue> values = readouts_of(snap);
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const ReadoutRow& row = readout_table()[k];
    line += (k ? "; " : "") + std::string(row.ascii_label) + " " + readout_text(row, values[k], " +- ");
  }
  std::printf("%s%s\n", line.c_str(), snap.settling ? " (settling)" : "");
  std::fflush(stdout);
}

// A step's scene is a new start (a preset) or a slider's change: the view's scale, the trace's
// restart mark and the pace the step suggests (unless --tau-per-second was given).
void Viewer::begin_lesson_step() {
  if (!lessons_.current().preset.empty()) column_top_.reset();
  history_.restart_tau = live_.restart_tau();
  if (lessons_.current().speed > 0 && !args_.tau_per_second_given) tau_per_second_ = lessons_.current().speed;
  lesson_done_frames_ = 0;
  if (lessons_.active()) lesson_status_ = lessons_.status(live_);
}

// --lesson-autoplay: the next step once this one's answer has shown long enough; after the
// last step, quit (a lesson played through, e.g. by a test).
void Viewer::autoplay_lesson() {
  if (!lessons_.active() || args_.lesson_autoplay < 0 || !lesson_status_.done) return;
  if (++lesson_done_frames_ < static_cast<std::uint64_t>(args_.lesson_autoplay * kFramesPerSecond)) return;
  if (lesson_status_.step == lesson_status_.steps) {
    quit_ = true;
    return;
  }
  perform(LiveCommand::lesson_next);
}

// The script's actions due at this frame (app/viewer_script.hpp; checked when it was loaded).
void Viewer::run_script() {
  for (; next_action_ < script_.size() && script_[next_action_].frame <= frame_; ++next_action_) {
    const ScriptAction& a = script_[next_action_];
    if (a.action == "key")
      perform(live_action(a.args[0])->command);
    else if (a.action == "set")
      set_value(a.args[0], std::stod(a.args[1]));
    else if (a.action == "preset")
      apply_preset(a.args[0]);
    else if (a.action == "pause")
      paused_ = true;
    else if (a.action == "resume")
      paused_ = false;
    else if (a.action == "step")
      perform(LiveCommand::step);
    else if (a.action == "screenshot")
      save_screenshot(a.args[0]);
    else if (a.action == "quit")
      quit_ = true;
  }
}

void Viewer::set_value(const std::string& key, double value) {
  if (key == "tau_per_second") {
    tau_per_second_ = std::clamp(value, 1e-3, 1e6);
    return;
  }
  live_.set(key, value);
  history_.restart_tau = live_.restart_tau();
}

void Viewer::apply_preset(const std::string& name) {
  live_.apply(live_preset(name, live_.scene()));
  column_top_.reset();  // a preset is a new scene: its own scale at once (a slider's change follows slowly)
  preset_ = name;
  history_.restart_tau = live_.restart_tau();
}

// ---- simulation ------------------------------------------------------------------------

// 1/60 s of the simulation's pace per frame, whatever the real frame rate (scripts replay
// exactly). An engine failure (e.g. a collapse at extreme sliders) pauses with its message.
void Viewer::advance_simulation() {
  if (paused_ && !step_once_) return;
  try {
    live_.advance(tau_per_second_ / kFramesPerSecond);
    history_.restart_tau = live_.restart_tau();  // moves when a transient after a change ends
  } catch (const EngineError& e) {
    paused_ = true;
    message_ = std::string("engine stopped: ") + e.what() + " (reset with r, or set tc)";
    live_.reset();
    history_ = {};
  }
  step_once_ = false;
}

// ---- drawing ---------------------------------------------------------------------------

void Viewer::draw_frame(const Snapshot& snap) {
  const render::PanelLayout panel =
      render::panel_layout(0, g_.width, g_.height, kMinInfoWidth, std::min(g_.height / 2, kMaxControlsHeight));
  const double column_top = column_top_.update(snap, !paused_);  // (a paused view stays still)
  render::clear_frame(g_.width, g_.height);
  render::PanelOverlay po;
  po.snapshot = &snap;
  po.layout = g_.scene->draw(snap, panel.view, view_, column_top, g_.width, g_.height);
  po.info = panel.info;
  po.history = &history_;
  po.collisions_per_second = tau_per_second_ * snap.scene.n / 2;
  po.rate_label = "collisions/s (simulated)";
  g_.overlay->options().log_histogram = log_histogram_;
  layout_ = nlohmann::json::object();
  g_.overlay->draw({po}, 1.0 / kFramesPerSecond, [&] {
    draw_controls(panel);
    if (lessons_.active()) draw_lesson(panel);
    if (help_) draw_help(panel);
  });
}

void Viewer::remember(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  layout_[name] = {a.x, a.y, b.x, b.y};
}

// A button of the action table; clicking it performs the action.
void Viewer::button(const LiveAction& action, bool on) {
  if (ImGui::Button(live_button_label(action, on).c_str())) perform(action.command);
  remember(action.layout_name);
}

void Viewer::draw_controls(const render::PanelLayout& panel) {
  const render::PixelRect& c = panel.controls;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(c.w), static_cast<float>(c.h)));
  ImGui::Begin("Controls", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  // the run's buttons in a row, as the table has them
  bool first = true;
  for (const char* key : {"space", "s", "r", "n"}) {
    if (!first) ImGui::SameLine();
    first = false;
    button(*live_action(key), paused_);
  }
  if (paused_) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "PAUSED");
  }
  float speed = static_cast<float>(tau_per_second_);
  if (ImGui::SliderFloat("tau per second", &speed, static_cast<float>(kLivePace.min), static_cast<float>(kLivePace.max),
                         "%.3g", ImGuiSliderFlags_Logarithmic))
    tau_per_second_ = speed;
  remember("speed");
  const SceneParams& sp = live_.scene();
  for (const LiveSlider& s : live_sliders()) {
    if (!slider_applies(s, sp)) continue;
    float v = static_cast<float>(scene_number(sp, *find_scene_key(s.key)));
    ImGui::SliderFloat(s.label, &v, static_cast<float>(s.min), static_cast<float>(s.max), "%.4g",
                       s.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
    remember(s.key);
    if (ImGui::IsItemDeactivatedAfterEdit()) set_value(s.key, v);
  }
  ImGui::Text("preset:");
  for (const auto& name : live_preset_names()) {
    ImGui::SameLine();
    if (ImGui::SmallButton(name.c_str())) apply_preset(name);
    remember("preset_" + name);
  }
  int mode = static_cast<int>(view_.mode);
  for (render::ViewMode m : render::kViewModes) {
    if (m != render::kViewModes[0]) ImGui::SameLine();
    ImGui::RadioButton(render::view_mode_name(m), &mode, static_cast<int>(m));
  }
  view_.mode = static_cast<render::ViewMode>(mode);
  ImGui::SameLine();
  ImGui::Checkbox("log P (l)", &log_histogram_);
  remember("log");
  button(*live_action("m"), recording_ != nullptr);
  ImGui::SameLine();
  button(*live_action("p"), false);
  const LiveSegment seg = live_.current();
  const LiveEstimate teff = live_.effective_temperature();
  const auto shown = [](double v, double e) {  // (ImGui's font is ASCII)
    return std::isfinite(e) ? format_value_error(v, e, " +- ") : value_error_text(v, e).value;
  };
  ImGui::Text("T_P %s  T_L %s  T_eff so far %s", shown(seg.T_P, seg.T_P_error).c_str(),
              shown(seg.T_L, std::nan("")).c_str(),
              std::isfinite(teff.value) ? shown(teff.value, teff.error).c_str() : "-- (change M/m)");
  ImGui::Text("%.0f frames/s   %s", fps_shown_, message_.c_str());
  if (!help_) ImGui::TextDisabled("h: keys and help");  // (the help opens on request, not over the view)
  ImGui::End();
}

void Viewer::draw_help(const render::PanelLayout& panel) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(panel.view.w) * 0.35f, 12), ImGuiCond_Always);
  ImGui::Begin("Help (h)", &help_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  for (const auto& line : live_help_lines()) ImGui::TextUnformatted(line.c_str());
  ImGui::Separator();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32);
  ImGui::TextWrapped("Preset %s: %s", preset_.c_str(), live_preset_description(preset_).c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

// The lesson's step over the view: its text and question, the run's progress, then the
// answer and its check, with Back / Next (the Left / Right keys).
void Viewer::draw_lesson(const render::PanelLayout& panel) {
  const LessonStatus& s = lesson_status_;
  const float width = static_cast<float>(panel.view.w) * 0.42f;
  ImGui::SetNextWindowPos(ImVec2(12, 12), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, 0), ImGuiCond_Always);
  const std::string title = "Lesson " + std::to_string(s.lesson) + ": " + s.title + "###lesson";
  ImGui::Begin(title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoResize);
  ImGui::Text("Step %d of %d", s.step, s.steps);
  ImGui::TextWrapped("%s", s.text.c_str());
  ImGui::Separator();
  ImGui::TextWrapped("%s", s.question.c_str());
  const std::string watched = "watch: " + s.watch;
  ImGui::ProgressBar(static_cast<float>(s.progress), ImVec2(-1, 0), watched.c_str());
  if (s.done) {
    ImGui::TextWrapped("%s", s.answer.c_str());
    if (s.check.has_claim) {
      const std::string holds = s.check.holds < 0 ? "no error yet" : s.check.holds ? "holds" : "does not hold";
      ImGui::TextWrapped("Claim: %s: %s", s.check.claim.c_str(), holds.c_str());
    }
  } else {
    ImGui::TextDisabled("(the answer shows once the step has run)");
  }
  button(*live_action("left"), false);
  ImGui::SameLine();
  button(*live_action("right"), false);
  remember("lesson");
  ImGui::End();
}

// ---- output ----------------------------------------------------------------------------

// Reads the frame back, hands it to the recording (cropped to even sides for H.264) and
// shows it in the window.
void Viewer::show_and_record() {
  image_.width = g_.width;
  image_.height = g_.height;
  g_.context->read_rgb(image_.rgb);
  if (recording_) {
    render::Image even = image_;
    if (g_.width % 2 || g_.height % 2) {
      even.width = g_.width & ~1;
      even.height = g_.height & ~1;
      even.rgb.resize(static_cast<std::size_t>(even.width) * even.height * 3);
      for (int y = 0; y < even.height; ++y)
        std::copy_n(image_.rgb.begin() + static_cast<std::ptrdiff_t>(y) * g_.width * 3, even.width * 3,
                    even.rgb.begin() + static_cast<std::ptrdiff_t>(y) * even.width * 3);
    }
    recording_->push(std::move(even));
  }
  SDL_UpdateTexture(g_.texture, nullptr, image_.rgb.data(), g_.width * 3);
  SDL_RenderClear(sdl_);
  SDL_RenderCopy(sdl_, g_.texture, nullptr, nullptr);
  SDL_RenderPresent(sdl_);
}

void Viewer::save_screenshot(const std::string& path) {
  render::write_png(path, image_);
  message_ = "saved " + path;
}

void Viewer::toggle_recording() {
  if (recording_) {
    recording_->finish();
    message_ = "recorded " + recording_path_;
    recording_.reset();
    return;
  }
  render::VideoOptions vo;
  vo.width = g_.width & ~1;
  vo.height = g_.height & ~1;
  vo.fps = static_cast<int>(kFramesPerSecond);
  char name[64];
  std::snprintf(name, sizeof name, "vibropiston_%06llu.mp4", static_cast<unsigned long long>(frame_));
  recording_path_ = name;
  recording_ = std::make_unique<render::VideoWriter>(name, vo);
  message_ = "recording " + recording_path_;
}

void Viewer::write_layout() {
  layout_["frame"] = frame_;
  layout_["window"] = {g_.width, g_.height};
  layout_["readouts"] = live_readouts(live_);
  write_file_atomic(args_.layout_file, layout_.dump() + "\n");
}

// At most 60 frames a second; the shown rate is smoothed over about 20 frames.
void Viewer::pace() {
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - last_frame_).count();
  if (dt < 1.0 / kFramesPerSecond)
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kFramesPerSecond - dt));
  const auto after = std::chrono::steady_clock::now();
  const double frame_dt = std::chrono::duration<double>(after - last_frame_).count();
  fps_shown_ = fps_shown_ > 0 ? 0.95 * fps_shown_ + 0.05 / frame_dt : 1 / frame_dt;
  last_frame_ = after;
}

}  // namespace vp::cli

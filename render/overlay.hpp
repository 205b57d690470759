// The overlay of a frame, drawn with Dear ImGui: per panel the parameters and running
// statistics, the live time-weighted histogram of ell with the unit Gaussian (linear or log
// scale), a Z*(tau) strip chart, the speed legend, the piston's M/m label and scale bars.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/measure/frame.hpp"
#include "render/imgui_renderer.hpp"
#include "render/scene_renderer.hpp"

struct ImGuiContext;

namespace vp::render {

// What a panel remembers between frames: the strip chart's trace.
struct PanelHistory {
  std::vector<float> tau, z_star;
  double restart_tau = -1;  // marked in the strip chart (statistics restarted), -1: none
  void add(const Snapshot& s);
};

struct PanelOverlay {
  const Snapshot* snapshot = nullptr;
  SceneLayout layout;
  PixelRect info;  // where the text, histogram and strip chart go
  const PanelHistory* history = nullptr;
  double collisions_per_second = 0;  // shown as is (a rate of simulated collisions per movie second)
  std::string rate_label = "collisions/s of movie";
};

// Where a panel's overlay went (for tests): the text's font scale and bottom, whether the
// charts had room, and the labels drawn in the views.
struct PanelOverlayLayout {
  float font_scale = 1;
  bool charts = true;
  float text_bottom = 0, panel_bottom = 0;
  struct Label {
    PixelRect rect;
    bool in_closeup;  // the close-up's label, else the whole column's (with its profile strip)
  };
  std::vector<Label> labels;
};

struct OverlayOptions {
  bool log_histogram = false;
  double font_scale = 1;
};

class Overlay {
 public:
  Overlay(int width, int height, const OverlayOptions& options);  // needs a current context
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;
  // `controls`, if given, adds interactive windows between ImGui's NewFrame and Render.
  void draw(const std::vector<PanelOverlay>& panels, double frame_seconds, const std::function<void()>& controls = {});
  // Input for the interactive viewer (the offscreen movie has none).
  void mouse(float x, float y, bool left, bool right, float wheel);
  bool wants_mouse() const;  // the pointer is over an ImGui window
  void resize(int width, int height);
  OverlayOptions& options() { return options_; }
  const std::vector<PanelOverlayLayout>& layouts() const { return layouts_; }  // of the last draw, per panel

 private:
  void panel(int index, const PanelOverlay& p);
  void view_labels(const PanelOverlay& p, PanelOverlayLayout& placed);
  std::vector<PanelOverlayLayout> layouts_;
  int width_, height_;
  OverlayOptions options_;
  ImGuiContext* context_ = nullptr;
  std::unique_ptr<ImGuiRenderer> renderer_;
};

}  // namespace vp::render

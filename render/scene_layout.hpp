// Where a frame's views go: pure geometry from the snapshot's sizes, the area and the view
// options (no GL), so it is tested alone and the renderer draws into what it says.
#pragma once

#include <string>

#include "core/engine/named_values.hpp"
#include "core/measure/frame.hpp"

namespace vp::render {

struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;  // origin at the frame's top left
};

// automatic: `stretched` where the column is taller than kStretchAspect widths (the research's
// dilute columns, drawn at true aspect, are a sliver and a close-up of a few disks), `both`
// elsewhere. stretched: the whole column across the area, x scaled up, disks as dots over the
// density profile, the piston against its running mean and +-sigma_Z. column, closeup, both:
// at true aspect (the whole column with its profile strip, the window under the piston).
enum class ViewMode { automatic, stretched, column, closeup, both };
constexpr std::array<NamedValue<ViewMode>, 5> kViewModeNames{{{ViewMode::automatic, "auto"},
                                                              {ViewMode::stretched, "stretched"},
                                                              {ViewMode::column, "column"},
                                                              {ViewMode::closeup, "closeup"},
                                                              {ViewMode::both, "both"}}};
constexpr double kStretchAspect = 3;
// Names as the command line, the viewer and the page spell them: auto, stretched, column,
// closeup, both; InputError naming the allowed ones otherwise.
ViewMode view_mode_named(const std::string& name, const std::string& key);
const char* view_mode_name(ViewMode mode);
// Every mode, in the order the viewer's `v` and the page's menu go through them.
constexpr ViewMode kViewModes[] = {ViewMode::automatic, ViewMode::stretched, ViewMode::both, ViewMode::column,
                                   ViewMode::closeup};
ViewMode next_view_mode(ViewMode mode);

struct ViewOptions {
  ViewMode mode = ViewMode::automatic;
  double closeup_zoom = 1;      // 1: the close-up is the column's width wide; 2: half of it
  double pan_x = 0, pan_z = 0;  // the close-up's window moved off its default, world units
  double speed_top = 0;         // speed at the top of the colour map (0: 2.5 v_W, or from the gas)
};

// Where a view put the system: world window and pixel rectangle.
struct ViewPlacement {
  bool shown = false;
  PixelRect rect;
  double x0 = 0, x1 = 1, z0 = 0, z1 = 1;  // world window
  double pixels_per_unit = 1;
  int to_px_x(double x) const { return rect.x + static_cast<int>((x - x0) / (x1 - x0) * rect.w); }
  int to_px_y(double z) const { return rect.y + rect.h - static_cast<int>((z - z0) / (z1 - z0) * rect.h); }
};

struct SceneLayout {
  ViewMode mode = ViewMode::both;          // what was drawn (automatic resolved)
  ViewPlacement column, profile, closeup;  // profile: the density strip beside the column
  ViewPlacement stretched;                 // x and z at different scales
  double speed_top = 1;
};

constexpr int kFloorPixels = 6;     // the floor's band below z = 0
constexpr int kProfilePixels = 36;  // width of the density-profile strip beside the whole column
constexpr int kLayoutMargin = 8;    // pixels around and between views

// The views of `snap` in `area`: the mode resolved (automatic: stretched where the column is
// taller than kStretchAspect widths), each view's pixel rectangle and world window.
// `column_top` is the height the whole-column views show (steady from frame to frame).
SceneLayout scene_layout(const Snapshot& snap, const PixelRect& area, const ViewOptions& options, double column_top);

}  // namespace vp::render

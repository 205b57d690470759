// Draws one snapshot of the system into a pixel rectangle of the frame: the disks (instanced,
// anti-aliased, coloured by speed), the piston, the vibrating floor, the column's density
// profile, and the frames of the views. Text (labels, scale bars' numbers, legend) is the
// overlay's job; this reports where things went so the overlay can label them.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/measure/frame.hpp"
#include "render/gl.hpp"
#include "render/shader.hpp"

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

class SceneRenderer {
 public:
  SceneRenderer();  // needs a current context
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // `column_top` is the height the whole-column view shows (steady from frame to frame).
  SceneLayout draw(const Snapshot& snap, const PixelRect& area, const ViewOptions& options, double column_top,
                   int frame_width, int frame_height);

 private:
  struct Vertex {
    float x, y, r, g, b, a;
  };
  void draw_view(const Snapshot& snap, const ViewPlacement& v, double speed_top, int fw, int fh);
  void draw_profile(const Snapshot& snap, const ViewPlacement& v, int fw, int fh);
  void draw_stretched(const Snapshot& snap, const ViewPlacement& v, double speed_top, int fw, int fh);
  void draw_disks(const ViewPlacement& v, double radius, double pixel_world, double speed_top, int fw, int fh);
  void flush_solids(const ViewPlacement& v, int fw, int fh);
  void rect(double x0, double z0, double x1, double z1, const float rgba[4]);

  Program disks_{"disk.vert", "disk.frag"};
  Program solids_{"solid.vert", "solid.frag"};
  void upload(const void* data, std::size_t bytes);  // into the next stream buffer, bound

  void add_disk_quad(float x, float z, float speed);
  static constexpr int kDiskVertexFloats = 5;  // corner (2), centre (2), speed

  GLuint disk_vao_ = 0;
  GLuint solid_vao_ = 0;
  std::array<GLuint, 16> stream_buffers_{};  // more than a frame's uploads
  std::size_t stream_next_ = 0;
  GLuint colour_map_ = 0;
  std::vector<float> disk_vertices_;
  std::vector<Vertex> solids_batch_;
};

// The speed colour map (assets/colormaps/speed.csv, embedded): 256 RGB triples in [0, 1].
const std::vector<float>& speed_colour_map();

}  // namespace vp::render

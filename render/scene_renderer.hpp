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
#include "render/scene_layout.hpp"
#include "render/shader.hpp"

namespace vp::render {

// The whole frame cleared (to black, as a fresh buffer is) before its views and overlay are
// drawn: the overlay's windows are translucent, and a frame drawn over the last one showed the
// last one's text through them (issue 41's ghost digits).
void clear_frame(int frame_width, int frame_height);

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
  void add_floor(double width, double floor_height, double tooth);  // the sawtooth band below z = 0
  // bars of the disks' count per band of height over [z0, z1), as long as (x1 - x0) at the fullest
  void add_profile(const Snapshot& snap, double x0, double x1, double z0, double z1, int bands, const float rgba[4]);
  bool add_average_profile(const Snapshot& snap, double x0, double x1, double xpx, double zpx, const float bars[4]);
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

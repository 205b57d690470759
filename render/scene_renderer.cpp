#include "render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/engine/scene.hpp"
#include "render/embedded.hpp"

namespace vp::render {

namespace {

constexpr float kBackground[4] = {0.07f, 0.08f, 0.10f, 1};
constexpr float kColumn[4] = {0.12f, 0.13f, 0.16f, 1};
constexpr float kPiston[4] = {0.82f, 0.83f, 0.88f, 1};
constexpr float kFloor[4] = {0.95f, 0.55f, 0.15f, 1};
constexpr float kFrame[4] = {0.95f, 0.95f, 0.95f, 0.9f};
constexpr float kProfileShade[4] = {0.45f, 0.62f, 0.90f, 0.22f};
constexpr float kSigmaBand[4] = {1.0f, 0.70f, 0.28f, 0.16f};   // L +- sigma_Z in the stretched view
constexpr float kMeanLine[4] = {1.0f, 0.70f, 0.28f, 0.9f};     // L
constexpr float kExactLine[4] = {0.95f, 0.95f, 0.55f, 0.85f};  // the exact equilibrium profile
constexpr int kPistonPixels = 6;                               // the piston bar is at least this thick
constexpr double kDotPixels = 2.2;                             // radius of a disk's dot in the stretched view

// World -> NDC for a placement, in a frame of fw x fh pixels.
void world_transform(const ViewPlacement& v, int fw, int fh, float scale[2], float offset[2]) {
  // px = rect.x + (x - x0)/(x1 - x0) rect.w ; ndc_x = 2 px / fw - 1
  const double sx = v.rect.w / (v.x1 - v.x0), sz = v.rect.h / (v.z1 - v.z0);
  scale[0] = static_cast<float>(2 * sx / fw);
  offset[0] = static_cast<float>(2 * (v.rect.x - v.x0 * sx) / fw - 1);
  // py = rect.y + rect.h - (z - z0) sz ; ndc_y = 1 - 2 py / fh
  scale[1] = static_cast<float>(2 * sz / fh);
  offset[1] = static_cast<float>(1 - 2 * (v.rect.y + v.rect.h + v.z0 * sz) / fh);
}

void scissor(const PixelRect& r, int fh) {
  glScissor(r.x, fh - r.y - r.h, r.w, r.h);
}

}  // namespace

const std::vector<float>& speed_colour_map() {
  static const std::vector<float> map = [] {
    std::vector<float> m;
    std::istringstream in{std::string(embedded("speed.csv"))};
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      float r, g, b;
      char c1, c2;
      std::istringstream ls(line);
      if (ls >> r >> c1 >> g >> c2 >> b) m.insert(m.end(), {r, g, b});
    }
    if (m.size() != 256 * 3) throw RenderError("speed.csv: expected 256 rows of r,g,b");
    return m;
  }();
  return map;
}

SceneRenderer::SceneRenderer() {
  // disks: per vertex a quad corner, the disk's centre and its speed
  glGenVertexArrays(1, &disk_vao_);
  glBindVertexArray(disk_vao_);
  glGenBuffers(static_cast<GLsizei>(stream_buffers_.size()), stream_buffers_.data());
  for (GLuint attribute : {0, 1, 2}) glEnableVertexAttribArray(attribute);

  glGenVertexArrays(1, &solid_vao_);
  glBindVertexArray(solid_vao_);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);

  const auto& map = speed_colour_map();
  glGenTextures(1, &colour_map_);
  glBindTexture(GL_TEXTURE_2D, colour_map_);
  // (half floats: WebGL2 filters 16-bit float textures but not 32-bit ones)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB16F, 256, 1, 0, GL_RGB, GL_FLOAT, map.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

SceneRenderer::~SceneRenderer() {
  glDeleteTextures(1, &colour_map_);
  glDeleteBuffers(static_cast<GLsizei>(stream_buffers_.size()), stream_buffers_.data());
  glDeleteVertexArrays(1, &disk_vao_);
  glDeleteVertexArrays(1, &solid_vao_);
}

void SceneRenderer::rect(double x0, double z0, double x1, double z1, const float c[4]) {
  const float X0 = static_cast<float>(x0), Z0 = static_cast<float>(z0), X1 = static_cast<float>(x1),
              Z1 = static_cast<float>(z1);
  const Vertex v[6] = {{X0, Z0, c[0], c[1], c[2], c[3]}, {X1, Z0, c[0], c[1], c[2], c[3]},
                       {X1, Z1, c[0], c[1], c[2], c[3]}, {X0, Z0, c[0], c[1], c[2], c[3]},
                       {X1, Z1, c[0], c[1], c[2], c[3]}, {X0, Z1, c[0], c[1], c[2], c[3]}};
  solids_batch_.insert(solids_batch_.end(), v, v + 6);
}

// The vibrating wall: a band below z = 0 of teeth `tooth` wide, across the period.
void SceneRenderer::add_floor(double width, double floor_height, double tooth) {
  const float c[4] = {kFloor[0], kFloor[1], kFloor[2], 1};
  for (double x = 0; x < width; x += tooth) {
    const Vertex tri[3] = {{static_cast<float>(x), static_cast<float>(-floor_height), c[0], c[1], c[2], c[3]},
                           {static_cast<float>(x + tooth), static_cast<float>(-floor_height), c[0], c[1], c[2], c[3]},
                           {static_cast<float>(x + tooth), 0.0f, c[0], c[1], c[2], c[3]}};
    solids_batch_.insert(solids_batch_.end(), tri, tri + 3);
  }
  rect(0, -floor_height * 0.35, width, 0, kFloor);
}

// The gas's height profile at this instant: the disks counted in `bands` bands over [z0, z1),
// each a bar from x0 as long as its count relative to the fullest band's.
void SceneRenderer::add_profile(const Snapshot& s, double x0, double x1, double z0, double z1, int bands,
                                const float rgba[4]) {
  const double band = (z1 - z0) / bands;
  std::vector<int> count(static_cast<std::size_t>(bands), 0);
  for (float z : s.z) {
    const int b = static_cast<int>((z - z0) / band);
    if (b >= 0 && b < bands) ++count[static_cast<std::size_t>(b)];
  }
  const int fullest = std::max(1, *std::max_element(count.begin(), count.end()));
  for (int b = 0; b < bands; ++b)
    if (count[b] > 0) rect(x0, z0 + b * band, x0 + (x1 - x0) * count[b] / fullest, z0 + (b + 1) * band, rgba);
}

// The gas's density profile averaged over the measurement (the live simulation's), as bars
// from x0 scaled to the fullest bin, and in equilibrium the exact profile over them as a
// stepped line 2 pixels wide (xpx, zpx: world units per pixel); false if the snapshot has none.
bool SceneRenderer::add_average_profile(const Snapshot& s, double x0, double x1, double xpx, double zpx,
                                        const float bars[4]) {
  if (s.profile.empty() || !(s.profile_bin > 0)) return false;
  double fullest = 0;
  for (double d : s.profile) fullest = std::max(fullest, d);
  for (double d : s.profile_exact) fullest = std::max(fullest, d);
  if (!(fullest > 0)) return false;
  const auto x_of = [&](double d) { return x0 + (x1 - x0) * d / fullest; };
  for (std::size_t b = 0; b < s.profile.size(); ++b)
    if (s.profile[b] > 0) rect(x0, b * s.profile_bin, x_of(s.profile[b]), (b + 1) * s.profile_bin, bars);
  for (std::size_t b = 0; b < s.profile_exact.size(); ++b) {
    const double x = x_of(s.profile_exact[b]), z_lo = b * s.profile_bin, z_hi = z_lo + s.profile_bin;
    rect(x - xpx, z_lo, x + xpx, z_hi, kExactLine);
    if (b + 1 < s.profile_exact.size()) {
      const double next = x_of(s.profile_exact[b + 1]);
      rect(std::min(x, next) - xpx, z_hi - zpx, std::max(x, next) + xpx, z_hi + zpx, kExactLine);
    }
  }
  return true;
}

void SceneRenderer::add_disk_quad(float x, float z, float speed) {
  // the triangles a strip of corners (-1,-1) (1,-1) (-1,1) (1,1) makes
  static constexpr float kCorners[6][2] = {{-1, -1}, {1, -1}, {-1, 1}, {-1, 1}, {1, -1}, {1, 1}};
  for (const auto& c : kCorners) disk_vertices_.insert(disk_vertices_.end(), {c[0], c[1], x, z, speed});
}

// Draws the quads of disk_vertices_ in the view's world units.
void SceneRenderer::draw_disks(const ViewPlacement& v, double radius, double pixel_world, double speed_top, int fw,
                               int fh) {
  disks_.use();
  float scale[2], offset[2];
  world_transform(v, fw, fh, scale, offset);
  glUniform2fv(disks_.uniform("world_scale"), 1, scale);
  glUniform2fv(disks_.uniform("world_offset"), 1, offset);
  glUniform1f(disks_.uniform("radius"), static_cast<float>(radius));
  glUniform1f(disks_.uniform("pixel_world"), static_cast<float>(pixel_world));
  glUniform1f(disks_.uniform("speed_top"), static_cast<float>(speed_top));
  glUniform1i(disks_.uniform("colour_map"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour_map_);
  glBindVertexArray(disk_vao_);
  upload(disk_vertices_.data(), disk_vertices_.size() * sizeof(float));
  const GLsizei stride = kDiskVertexFloats * sizeof(float);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(disk_vertices_.size() / kDiskVertexFloats));
}

// The stretched column: world x over the rectangle's width, world z over its height (each its
// own scale), so the piston's excursions show against its mean and the gas below it. Disks
// are dots of kDotPixels, drawn in pixel units (a disk at two scales would be an ellipse).
void SceneRenderer::draw_stretched(const Snapshot& s, const ViewPlacement& v, double speed_top, int fw, int fh) {
  scissor(v.rect, fh);
  const double zpx = (v.z1 - v.z0) / v.rect.h;  // world z per pixel
  rect(0, 0, s.scene.width, s.piston_z, kColumn);
  // the density profile under the dots: averaged over the measurement where the snapshot has
  // one (live), else this instant's in bands 12 pixels high
  const double xpx = (v.x1 - v.x0) / v.rect.w;
  if (!add_average_profile(s, 0, s.scene.width, xpx, zpx, kProfileShade))
    add_profile(s, 0, s.scene.width, 0, s.piston_z, std::max(1, static_cast<int>(s.piston_z / zpx / 12)),
                kProfileShade);
  add_floor(s.scene.width, kFloorPixels * zpx, s.scene.width / 40);
  // the piston's running mean L and its band L +- sigma_Z (once there are statistics)
  if (std::isfinite(s.L) && std::isfinite(s.sigma) && s.sigma > 0) {
    rect(0, s.L - s.sigma, s.scene.width, s.L + s.sigma, kSigmaBand);
    rect(0, s.L - 1.5 * zpx, s.scene.width, s.L + 1.5 * zpx, kMeanLine);  // 3 pixels
  }
  flush_solids(v, fw, fh);

  // dots in pixel units
  ViewPlacement pixels = v;
  pixels.x0 = 0;
  pixels.x1 = v.rect.w;
  pixels.z0 = 0;
  pixels.z1 = v.rect.h;
  disk_vertices_.clear();
  const double to_x = v.rect.w / (v.x1 - v.x0), to_z = v.rect.h / (v.z1 - v.z0);
  for (int i = 0; i < s.scene.n; ++i)
    add_disk_quad(static_cast<float>((s.x[i] - v.x0) * to_x), static_cast<float>((s.z[i] - v.z0) * to_z), s.speed[i]);
  draw_disks(pixels, kDotPixels, 1, speed_top, fw, fh);

  // the piston: a bar kPistonPixels thick from its face up
  rect(0, s.piston_z, s.scene.width, s.piston_z + kPistonPixels * zpx, kPiston);
  flush_solids(v, fw, fh);
}

// Each upload goes to the next buffer of a ring: re-specifying a buffer that a draw of this
// frame still reads makes WebGL (ANGLE) wait for that draw, 1-2 ms each in software.
void SceneRenderer::upload(const void* data, std::size_t bytes) {
  const GLuint buffer = stream_buffers_[stream_next_];
  stream_next_ = (stream_next_ + 1) % stream_buffers_.size();
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

void SceneRenderer::flush_solids(const ViewPlacement& v, int fw, int fh) {
  if (solids_batch_.empty()) return;
  float scale[2], offset[2];
  world_transform(v, fw, fh, scale, offset);
  solids_.use();
  glUniform2fv(solids_.uniform("world_scale"), 1, scale);
  glUniform2fv(solids_.uniform("world_offset"), 1, offset);
  glBindVertexArray(solid_vao_);
  upload(solids_batch_.data(), solids_batch_.size() * sizeof(Vertex));
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(2 * sizeof(float)));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(solids_batch_.size()));
  solids_batch_.clear();
}

void SceneRenderer::draw_view(const Snapshot& s, const ViewPlacement& v, double speed_top, int fw, int fh) {
  scissor(v.rect, fh);
  const double px = 1 / v.pixels_per_unit;  // world units per pixel
  // column interior
  rect(0, 0, s.scene.width, s.piston_z, kColumn);
  const double floor_h = kFloorPixels * px;
  add_floor(s.scene.width, floor_h, std::max(floor_h, s.scene.width / 40));
  flush_solids(v, fw, fh);

  // Each disk a quad of two triangles (corner, centre, speed per vertex), and its periodic
  // images at -W and +W where they reach into the view. (Not instanced: software WebGL runs
  // an instanced draw as one draw per instance, 25 ms a frame for the column's images.)
  disk_vertices_.clear();
  const double drawn = std::max(s.scene.diameter / 2, 0.75 * px);
  const double reach = drawn + 2 * px;  // with the anti-aliased rim
  for (int i = 0; i < s.scene.n; ++i) {
    if (s.z[i] + s.scene.diameter < v.z0 || s.z[i] - s.scene.diameter > v.z1) continue;
    for (double image : {-s.scene.width, 0.0, s.scene.width}) {
      const float x = s.x[i] + static_cast<float>(image);
      if (x + reach < v.x0 || x - reach > v.x1) continue;
      add_disk_quad(x, s.z[i], s.speed[i]);
    }
  }
  draw_disks(v, s.scene.diameter / 2, px, speed_top, fw, fh);

  // the piston: a bar from its face up, at least kPistonPixels thick
  const double thick = std::max(s.scene.diameter, kPistonPixels * px);
  rect(0, s.piston_z, s.scene.width, s.piston_z + thick, kPiston);
  flush_solids(v, fw, fh);
}

void SceneRenderer::draw_profile(const Snapshot& s, const ViewPlacement& v, int fw, int fh) {
  // The gas's height profile (averaged over the measurement when live, else this instant's in
  // bands of 4 pixels): where the disks are when they are too small to see.
  scissor(v.rect, fh);
  rect(v.x0, v.z0, v.x1, v.z1, kColumn);
  const float bars[4] = {0.45f, 0.62f, 0.90f, 0.9f};
  const double px = 1 / v.pixels_per_unit;
  if (!add_average_profile(s, v.x0, v.x1, px, px, bars))
    add_profile(s, v.x0, v.x1, v.z0, v.z1, std::max(1, v.rect.h / 4), bars);
  rect(v.x0, s.piston_z, v.x1, s.piston_z + 2 * px, kPiston);
  rect(v.x0, -kFloorPixels * px, v.x1, 0, kFloor);
  flush_solids(v, fw, fh);
}

void clear_frame(int frame_width, int frame_height) {
  glViewport(0, 0, frame_width, frame_height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
}

SceneLayout SceneRenderer::draw(const Snapshot& s, const PixelRect& area, const ViewOptions& o, double column_top,
                                int fw, int fh) {
  glViewport(0, 0, fw, fh);  // (WebGL keeps the viewport of the canvas's first size)
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  scissor(area, fh);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);

  SceneLayout layout = scene_layout(s, area, o, column_top);
  if (layout.stretched.shown) {
    draw_stretched(s, layout.stretched, layout.speed_top, fw, fh);
    glDisable(GL_SCISSOR_TEST);
    return layout;
  }
  if (layout.column.shown) {
    draw_view(s, layout.column, layout.speed_top, fw, fh);
    draw_profile(s, layout.profile, fw, fh);
  }
  if (layout.closeup.shown) draw_view(s, layout.closeup, layout.speed_top, fw, fh);
  if (layout.column.shown && layout.closeup.shown) {
    // the close-up's window marked on the overview
    scissor(area, fh);
    const ViewPlacement& c = layout.column;
    const double px = 1 / c.pixels_per_unit;
    const double z0 = layout.closeup.z0, z1 = layout.closeup.z1;
    const double xa = c.x0, xb = c.x1;
    const double t = 1.5 * px;
    rect(xa, z0, xb, z0 + t, kFrame);
    rect(xa, z1 - t, xb, z1, kFrame);
    rect(xa, z0, xa + t, z1, kFrame);
    rect(xb - t, z0, xb, z1, kFrame);
    ViewPlacement wide = c;
    wide.rect.w += 4;
    flush_solids(wide, fw, fh);
  }
  glDisable(GL_SCISSOR_TEST);
  return layout;
}

}  // namespace vp::render

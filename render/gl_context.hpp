// An offscreen OpenGL 3.3+ core context (OSMesa, llvmpipe on Debian 12) drawing into memory.
#pragma once

#include <cstdint>
#include <vector>

#include "render/gl.hpp"

namespace vp::render {

class OffscreenContext {
 public:
  OffscreenContext(int width, int height);  // throws RenderError
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  void make_current();  // on the calling thread
  int width() const { return width_; }
  int height() const { return height_; }
  // The finished frame as RGB rows from the top (waits for the GL to finish).
  void read_rgb(std::vector<std::uint8_t>& rgb);

 private:
  OSMesaContext context_ = nullptr;
  int width_, height_;
  std::vector<std::uint8_t> buffer_;  // RGBA, rows from the bottom
};

}  // namespace vp::render

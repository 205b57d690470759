// A frame in memory: RGB, 8 bits per channel, rows from the top.
#pragma once

#include <cstdint>
#include <vector>

namespace vp::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

}  // namespace vp::render

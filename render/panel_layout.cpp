#include "render/panel_layout.hpp"

#include <algorithm>

namespace vp::render {

PanelLayout panel_layout(int x0, int x1, int height, int min_info_width, int controls_height) {
  const int width = x1 - x0;
  const int info_w = std::min(std::max(min_info_width, width * 2 / 5), width / 2);
  PanelLayout l;
  l.view = {x0, 0, width - info_w, height};
  l.controls = {x1 - info_w, 4, info_w - 4, controls_height};
  // 4 pixels of margin above and below the info, and between it and the controls
  l.info = {x1 - info_w, controls_height + 4, info_w - 4, height - controls_height - 8};
  return l;
}

}  // namespace vp::render

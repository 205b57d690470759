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

std::vector<std::vector<std::string>> flow_lines(const std::vector<std::string>& fields, float width, float gap,
                                                 const std::function<float(const std::string&)>& measure) {
  std::vector<std::vector<std::string>> lines;
  float used = 0;
  for (const std::string& f : fields) {
    const float w = measure(f);
    if (!lines.empty() && used + gap + w <= width) {
      lines.back().push_back(f);
      used += gap + w;
    } else {
      lines.push_back({f});
      used = w;
    }
  }
  return lines;
}

}  // namespace vp::render

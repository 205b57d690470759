// How a frame is cut into panels: each panel is its scene view (left) and an info column
// (right: the readouts, the histogram of ell and the Z*(tau) strip chart), with room for
// controls at the top of the info column in the interactive viewer. One function for the
// movie and the viewer, so both frames are laid out alike.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/scene_renderer.hpp"

namespace vp::render {

struct PanelLayout {
  PixelRect view;      // where the scene renderer draws the column and the close-up
  PixelRect controls;  // the viewer's controls (height 0 in a movie)
  PixelRect info;      // the overlay's text, histogram and strip chart
};

// The panel spanning columns [x0, x1) of a frame `height` pixels tall. The info column takes
// 2/5 of the panel's width, at least `min_info_width` and at most half; `controls_height`
// pixels at its top are left for controls.
PanelLayout panel_layout(int x0, int x1, int height, int min_info_width, int controls_height);

// Fields of text ("M/m 30", "L* 6.447") laid out left to right, `gap` apart, a new line begun
// where the next field would pass `width`: a field is never cut or broken (one wider than the
// panel gets a line of its own). `measure` gives a text's width.
std::vector<std::vector<std::string>> flow_lines(const std::vector<std::string>& fields, float width, float gap,
                                                 const std::function<float(const std::string&)>& measure);

}  // namespace vp::render

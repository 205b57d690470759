// How movie and viewer frames are cut into the scene view, the controls and the info column.
#include <catch2/catch.hpp>

#include "render/panel_layout.hpp"

using namespace vp::render;

TEST_CASE("panel layout: view and info column tile the panel, info 2/5 within its bounds", "[panel_layout]") {
  // a movie panel (no controls): the middle third of a 1920-pixel frame
  const PanelLayout movie = panel_layout(640, 1280, 720, 220, 0);
  CHECK(movie.view.x == 640);
  CHECK(movie.view.w + (movie.info.w + 4) == 640);  // view, info and its 4-pixel margin fill the panel
  CHECK(movie.info.w + 4 == 256);                   // 2/5 of 640
  CHECK(movie.info.y == 4);
  CHECK(movie.info.h == 712);
  CHECK(movie.controls.h == 0);
  // narrow panels keep the info legible, but never wider than half the panel
  CHECK(panel_layout(0, 400, 720, 220, 0).info.w + 4 == 200);
  CHECK(panel_layout(0, 500, 720, 220, 0).info.w + 4 == 220);
  // the viewer: controls on top of the info column, the info below them
  const PanelLayout viewer = panel_layout(0, 1280, 720, 300, 330);
  CHECK(viewer.view.w == 1280 - 512);
  CHECK(viewer.controls.x == viewer.info.x);
  CHECK(viewer.controls.y == 4);
  CHECK(viewer.controls.h == 330);
  CHECK(viewer.info.y == 334);
  CHECK(viewer.info.y + viewer.info.h == 720 - 4);
}

TEST_CASE("overlay text: fields flow into lines that fit, never cut or broken", "[panel_layout]") {
  const auto measure = [](const std::string& t) { return 7.0f * static_cast<float>(t.size()); };  // 7 px a character
  const std::vector<std::string> fields = {"alpha 0.95", "alpha_P 0.99", "M/m 150", "collisions/s of movie",
                                           "1.05e+04"};
  const auto lines = flow_lines(fields, 200, 14, measure);
  std::vector<std::string> joined;
  for (const auto& line : lines) {
    float w = -14;
    for (const auto& f : line) w += 14 + measure(f), joined.push_back(f);
    CHECK(w <= 200);
  }
  CHECK(joined == fields);  // every field once, whole, in order
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] == std::vector<std::string>{"alpha 0.95", "alpha_P 0.99"});  // 70 + 14 + 84 px
  CHECK(lines[1] == std::vector<std::string>{"M/m 150"});                     // + 14 + 147 would be 210
  CHECK(lines[3] == std::vector<std::string>{"1.05e+04"});                    // whole, on its own line
  // a field wider than the panel gets a line of its own
  CHECK(flow_lines({"a", std::string(40, 'x'), "b"}, 200, 14, measure).size() == 3);
}

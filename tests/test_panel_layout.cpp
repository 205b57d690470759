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

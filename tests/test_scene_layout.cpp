// Where a frame's views go (render/scene_layout): pure geometry, no GL.
#include <catch2/catch.hpp>

#include "render/scene_layout.hpp"

using namespace vp;
using namespace vp::render;

namespace {
Snapshot column(double width, double piston_z) {
  Snapshot s;
  s.scene.width = width;
  s.scene.diameter = 1;
  s.piston_z = piston_z;
  s.speed_unit = 2;
  return s;
}
bool inside(const PixelRect& r, const PixelRect& area) {
  return r.x >= area.x && r.y >= area.y && r.x + r.w <= area.x + area.w && r.y + r.h <= area.y + area.h;
}
}  // namespace

TEST_CASE("auto: a tall column is stretched, a short one shown at true aspect", "[layout]") {
  const PixelRect area{0, 0, 1280, 720};
  const SceneLayout tall = scene_layout(column(70, 1000), area, {}, 0);
  CHECK(tall.mode == ViewMode::stretched);
  CHECK(tall.stretched.shown);
  CHECK_FALSE(tall.column.shown);
  CHECK(tall.stretched.x0 == 0);
  CHECK(tall.stretched.x1 == 70);
  CHECK(tall.stretched.z1 >= 1000 * 1.05);  // the whole column, with room above the piston
  CHECK(tall.stretched.z0 < 0);             // and the floor's band below z = 0
  CHECK(inside(tall.stretched.rect, area));
  CHECK(tall.speed_top == 5);  // 2.5 speed units

  const SceneLayout low = scene_layout(column(70, 100), area, {}, 0);
  CHECK(low.mode == ViewMode::both);
  CHECK(low.column.shown);
  CHECK(low.profile.shown);
  CHECK(low.closeup.shown);
  // true aspect: one scale in x and z, the column and its strip left of the close-up
  CHECK(low.column.rect.w == Approx(70 * low.column.pixels_per_unit).margin(1));
  CHECK(low.profile.rect.x > low.column.rect.x + low.column.rect.w - 1);
  CHECK(low.closeup.rect.x > low.profile.rect.x + low.profile.rect.w);
  for (const auto* v : {&low.column, &low.profile, &low.closeup}) CHECK(inside(v->rect, area));
}

TEST_CASE("the close-up follows the piston and the options", "[layout]") {
  const PixelRect area{10, 20, 800, 600};
  ViewOptions o;
  o.mode = ViewMode::closeup;
  o.closeup_zoom = 2;
  const SceneLayout l = scene_layout(column(70, 300), area, o, 0);
  CHECK_FALSE(l.column.shown);
  CHECK(l.closeup.x1 - l.closeup.x0 == Approx(35));  // zoom 2: half the width
  const double h = l.closeup.z1 - l.closeup.z0;
  CHECK(300 == Approx(l.closeup.z0 + 0.8 * h));  // the piston's face at 80% of the height
  o.pan_z = 5;
  CHECK(scene_layout(column(70, 300), area, o, 0).closeup.z0 == Approx(l.closeup.z0 + 5));
  o.mode = ViewMode::column;
  o.speed_top = 7;
  const SceneLayout c = scene_layout(column(70, 300), area, o, 600);
  CHECK(c.column.shown);
  CHECK_FALSE(c.closeup.shown);
  CHECK(c.column.z1 >= 600);  // column_top: the height the whole-column view holds
  CHECK(c.speed_top == 7);
}

#include "render/scene_layout.hpp"

#include <algorithm>
#include <cmath>

#include "core/engine/scene.hpp"

namespace vp::render {

ViewMode view_mode_named(const std::string& name, const std::string& key) {
  if (const NamedValue<ViewMode>* row = find_named(kViewModeNames, name)) return row->value;
  throw InputError(key + " '" + name + "' is not one of " + names_list(kViewModeNames));
}

const char* view_mode_name(ViewMode mode) {
  return name_of(kViewModeNames, mode);
}

ViewMode next_view_mode(ViewMode mode) {
  const std::size_t count = sizeof kViewModes / sizeof kViewModes[0];
  for (std::size_t k = 0; k < count; ++k)
    if (kViewModes[k] == mode) return kViewModes[(k + 1) % count];
  return kViewModes[0];
}

SceneLayout scene_layout(const Snapshot& s, const PixelRect& area, const ViewOptions& o, double column_top) {
  SceneLayout layout;
  layout.speed_top = o.speed_top > 0 ? o.speed_top : (s.speed_unit > 0 ? 2.5 * s.speed_unit : 3.0);
  const int margin = kLayoutMargin;
  const int floor_room = kFloorPixels + 4;
  PixelRect column_rect, closeup_rect;
  const double top = std::max(column_top, s.piston_z * 1.05 + s.scene.diameter);
  ViewMode mode = o.mode;
  if (mode == ViewMode::automatic) mode = top > kStretchAspect * s.scene.width ? ViewMode::stretched : ViewMode::both;
  layout.mode = mode;
  if (mode == ViewMode::stretched) {
    ViewPlacement& v = layout.stretched;
    v.shown = true;
    v.rect = {area.x + margin, area.y + margin, area.w - 2 * margin, area.h - 2 * margin};
    const double zpx = top / std::max(1, v.rect.h - floor_room);  // world z per pixel
    v.pixels_per_unit = 1 / zpx;                                  // (in z)
    v.x0 = 0;
    v.x1 = s.scene.width;
    v.z0 = -floor_room * zpx;
    v.z1 = v.z0 + v.rect.h * zpx;
    return layout;
  }
  if (mode != ViewMode::closeup) {
    // Honest aspect, one scale in x and z: the whole height `top` fits, and the column is as
    // wide as that makes it (a tall dilute column is a few pixels wide; the profile strip
    // beside it shows where the gas is).
    const int h = area.h - 2 * margin;
    const int max_w = mode == ViewMode::column ? area.w - 2 * margin - kProfilePixels - margin
                                               : std::max(4, area.w / 4 - kProfilePixels - margin);
    const double ppu = std::min((h - floor_room) / top, max_w / s.scene.width);
    const int w = std::max(3, static_cast<int>(std::lround(s.scene.width * ppu)));
    ViewPlacement& c = layout.column;
    c.shown = true;
    c.rect = {area.x + margin, area.y + margin, w, h};
    c.pixels_per_unit = ppu;
    c.x0 = 0;
    c.x1 = w / ppu;
    c.z0 = -floor_room / ppu;
    c.z1 = c.z0 + h / ppu;
    ViewPlacement& p = layout.profile;
    p = c;
    p.rect.x = c.rect.x + w + margin / 2;
    p.rect.w = kProfilePixels;
    p.x0 = 0;
    p.x1 = s.scene.width;  // stretched in x: a profile, not a picture
    column_rect = c.rect;
    column_rect.w = w + margin / 2 + kProfilePixels;
  }
  if (mode != ViewMode::column) {
    const int x = mode == ViewMode::both ? column_rect.x + column_rect.w + 3 * margin : area.x + margin;
    closeup_rect = {x, area.y + margin, area.x + area.w - margin - x, area.h - 2 * margin};
    ViewPlacement& c = layout.closeup;
    c.shown = true;
    c.rect = closeup_rect;
    const double world_w = s.scene.width / std::max(o.closeup_zoom, 1e-3);
    c.pixels_per_unit = closeup_rect.w / world_w;
    const double world_h = closeup_rect.h / c.pixels_per_unit;
    // follow the piston: its face at 80% of the window's height (but never below the floor)
    // (the viewer's pan moves the window off that, in world units)
    c.z0 = std::max(-kFloorPixels * 2 / c.pixels_per_unit, s.piston_z - 0.8 * world_h + o.pan_z);
    c.z1 = c.z0 + world_h;
    c.x0 = 0.5 * (s.scene.width - world_w) + o.pan_x;
    c.x1 = c.x0 + world_w;
  }
  return layout;
}

}  // namespace vp::render

// One quad per disk (and per periodic image, its centre shifted by -W or +W). Disks smaller
// than a pixel are drawn one pixel wide with their alpha scaled by the area ratio, so a
// sub-pixel gas shades the column by its true coverage.
layout(location = 0) in vec2 corner;   // unit quad corner in [-1, 1]^2
layout(location = 1) in vec2 centre;   // disk centre, world units
layout(location = 2) in float speed;

uniform vec2 world_scale;    // world -> normalised device coordinates
uniform vec2 world_offset;
uniform float radius;        // world units
uniform float pixel_world;   // world units per pixel
uniform float speed_top;     // speed at the top of the colour map

out vec2 local;          // position in units of the drawn radius
out float coverage;      // true area / drawn area
out float edge;          // one pixel, in units of the drawn radius
out float colour_coord;

void main() {
  float drawn = max(radius, 0.75 * pixel_world);
  coverage = (radius * radius) / (drawn * drawn);
  edge = pixel_world / drawn;
  local = corner * (1.0 + edge);  // room for the anti-aliased rim
  vec2 world = centre + local * drawn;
  gl_Position = vec4(world * world_scale + world_offset, 0.0, 1.0);
  colour_coord = clamp(speed / speed_top, 0.0, 1.0);
}

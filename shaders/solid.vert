// Flat-coloured triangles (piston, floor, frames, bars, shaded profiles) in world units.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 colour_in;

uniform vec2 world_scale;
uniform vec2 world_offset;

out vec4 colour_v;

void main() {
  gl_Position = vec4(position * world_scale + world_offset, 0.0, 1.0);
  colour_v = colour_in;
}

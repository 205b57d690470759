// Dear ImGui's draw lists: pixel positions (origin top left), font-atlas coordinates, colour.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour_in;

uniform vec2 display_size;

out vec2 uv_v;
out vec4 colour_v;

void main() {
  uv_v = uv;
  colour_v = colour_in;
  gl_Position = vec4(2.0 * position.x / display_size.x - 1.0, 1.0 - 2.0 * position.y / display_size.y, 0.0, 1.0);
}

in vec2 local;
in float coverage;
in float edge;
in float colour_coord;

uniform sampler2D colour_map;  // 256 x 1

out vec4 colour;

void main() {
  // coverage of this pixel by the disk, linear across a one-pixel rim: anti-aliased edge
  float inside = clamp((1.0 - length(local)) / edge + 0.5, 0.0, 1.0);
  if (inside <= 0.0) discard;
  vec3 rgb = texture(colour_map, vec2(colour_coord * (255.0 / 256.0) + 0.5 / 256.0, 0.5)).rgb;
  colour = vec4(rgb, inside * coverage);
}

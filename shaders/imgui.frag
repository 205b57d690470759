in vec2 uv_v;
in vec4 colour_v;

uniform sampler2D atlas;

out vec4 colour;

void main() { colour = colour_v * texture(atlas, uv_v); }

in vec4 colour_v;
out vec4 colour;

void main() { colour = colour_v; }

#version 330 core
// The engine's shaded raycast, drawn as it came (8-bit RGBA texture).
in vec2 texCoord;
out vec4 colour;
uniform sampler2D image;

void main() { colour = texture(image, texCoord); }

#version 330 core
// One colour per draw call: the object's colour, or the highlight.
uniform vec4 lineColour;
out vec4 colour;

void main() { colour = lineColour; }

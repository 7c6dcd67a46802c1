#version 330 core
// The model view's raycast image: a quad over the whole viewport (the viewport is the
// image's letterboxed rectangle), texture row 0 at the top like the image.
layout(location = 0) in vec2 position;  // NDC, [-1, 1]^2
out vec2 texCoord;

void main() {
  texCoord = vec2(0.5 * (position.x + 1.0), 0.5 * (1.0 - position.y));
  gl_Position = vec4(position, 0.0, 1.0);
}

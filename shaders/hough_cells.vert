#version 330 core
// The Hough-space view's cells and detection markers as point sprites: each point has
// its camera-frame position (metres), a colour and a size in pixels at one metre from
// the eye, so nearer cells are drawn larger.
layout(location = 0) in vec3 position;  // camera frame, metres
layout(location = 1) in vec4 colour;
layout(location = 2) in float size;     // pixels at one metre from the eye

uniform mat4 viewProjection;
uniform mat4 view;

out vec4 pointColour;

void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  float distance = max(0.1, -(view * vec4(position, 1.0)).z);
  gl_PointSize = clamp(size / distance, 2.0, 64.0);
  pointColour = colour;
}

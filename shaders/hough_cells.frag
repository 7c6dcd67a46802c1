#version 330 core
// Round point sprites: fragments outside the disc are discarded, the rim is darkened so
// that overlapping cells stay apart.
in vec4 pointColour;
out vec4 fragColour;

void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r = dot(p, p);
  if (r > 1.0) discard;
  fragColour = vec4(pointColour.rgb * (1.0 - 0.35 * r), pointColour.a);
}

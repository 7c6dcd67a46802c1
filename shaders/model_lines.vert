#version 330 core
// Box edges and gizmo lines: world points (metres) through T_camera_world and the
// render's pinhole camera (worldToClip, built with GLM in ui/views/GlProjection.cpp).
layout(location = 0) in vec3 position;  // world, metres
uniform mat4 worldToClip;

void main() { gl_Position = worldToClip * vec4(position, 1.0); }

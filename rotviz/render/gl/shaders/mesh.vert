// SPDX-License-Identifier: MIT
#version 330 core
// World-space triangles (figure geometry is built on the CPU in world coordinates).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;  // display (sRGB) values, straight alpha
layout(location = 3) in float a_lit;   // 1 = Lambert-lit, 0 = flat unlit colour

uniform mat4 u_view_proj;

out vec3 v_position;
out vec3 v_normal;
out vec4 v_color;
out float v_lit;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_color = a_color;
  v_lit = a_lit;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}

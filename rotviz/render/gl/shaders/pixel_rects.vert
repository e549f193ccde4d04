// SPDX-License-Identifier: MIT
#version 330 core
// Rectangles given in window pixels (two triangles each), over a viewport of u_size pixels: the
// resolve's covered cells (rotviz/render/gl/msaa_resolve.cpp).
layout(location = 0) in vec2 a_pixel;
uniform vec2 u_size;
void main() {
  gl_Position = vec4(a_pixel / u_size * 2.0 - 1.0, 0.0, 1.0);
}

// SPDX-License-Identifier: MIT
#version 330 core
// The font atlas is coverage only (GL_R8); ImGui colours are straight alpha, the framebuffer
// blends premultiplied (glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)), so premultiply here.
in vec2 v_uv;
in vec4 v_color;

uniform sampler2D u_atlas;

out vec4 frag_color;

void main() {
  float a = v_color.a * texture(u_atlas, v_uv).r;
  frag_color = vec4(v_color.rgb * a, a);
}

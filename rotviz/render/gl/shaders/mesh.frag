// SPDX-License-Identifier: MIT
// Opaque geometry and the single translucent layer of D (shade.glsl comes before this);
// closed surfaces are drawn back-face culled.
out vec4 frag_color;

void main() { frag_color = shade(v_color); }

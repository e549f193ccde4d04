// SPDX-License-Identifier: MIT
#version 330 core
// The 4× MSAA resolve: the mean of the pixel's samples, as glBlitFramebuffer's resolve computes
// it (sum in sample order, then × 1/4).
uniform sampler2DMS u_samples;
out vec4 frag_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = texelFetch(u_samples, p, 0);
  sum += texelFetch(u_samples, p, 1);
  sum += texelFetch(u_samples, p, 2);
  sum += texelFetch(u_samples, p, 3);
  frag_color = sum * 0.25;
}

// SPDX-License-Identifier: MIT
// A body's outline, visible or hidden part (Polyline::hidden; rotviz/render/gl/renderer.cpp):
// u_body_depth holds the nearest body surface per sample. u_hidden = 0 draws the outline's
// own tubes where they are not behind it (u_bias: the tube's own thickness in depth, so an
// edge lying on its face counts as in front of it); u_hidden = 1 draws the thinner, lighter
// tubes of the hidden pen where they are behind it, at a depth just in front of that surface:
// drawn over the surface that hides them, under anything else in front of it.
uniform sampler2DMS u_body_depth;
uniform int u_hidden;
uniform float u_bias;

out vec4 frag_color;

void main() {
  float body = texelFetch(u_body_depth, ivec2(gl_FragCoord.xy), gl_SampleID).r;
  bool behind = gl_FragCoord.z > body + u_bias;
  if (behind != (u_hidden != 0)) discard;
  // 64 float steps in front of the surface (≈ 4e−6 at depth ½): the body, drawn with LEQUAL
  // at exactly `body` (the same triangles as the depth pre-pass), does not cover it.
  gl_FragDepth = u_hidden != 0 ? uintBitsToFloat(floatBitsToUint(body) - 64u) : gl_FragCoord.z;
  frag_color = shade(v_color);
}

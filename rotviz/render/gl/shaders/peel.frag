// SPDX-License-Identifier: MIT
// One layer of depth peeling (rotviz/render/gl/renderer.cpp), front to back, per sample
// (gl_SampleID: sample-rate shading, so MSAA edges stay exact): the nearest translucent
// fragment behind the previous layer (u_prev_depth, unless u_first) and not behind the opaque
// scene (u_opaque_depth). The depth written is gl_FragCoord.z itself, so the next layer
// compares against exactly the value compared here. Back faces (the far walls of a glass
// body) get alpha × u_back_alpha, as Surface::back_alpha asks.
uniform sampler2DMS u_opaque_depth;
uniform sampler2DMS u_prev_depth;
uniform int u_first;
uniform float u_back_alpha;

out vec4 frag_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float z = gl_FragCoord.z;
  if (z > texelFetch(u_opaque_depth, p, gl_SampleID).r) discard;
  if (u_first == 0 && z <= texelFetch(u_prev_depth, p, gl_SampleID).r) discard;
  gl_FragDepth = z;
  vec4 c = v_color;
  if (dot(v_normal, to_eye_at(v_position)) < 0.0) c.a *= u_back_alpha;
  frag_color = shade(c);
}

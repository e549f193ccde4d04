// SPDX-License-Identifier: MIT
// The outline pieces no body surface can hide (rotviz/render/gl/outline_visibility.hpp): what
// outline.frag draws of them, without its depth reads. It reads gl_SampleID, as outline.frag
// does, so that it too runs per sample with its inputs at each sample (the same pixels); the
// comparison with u_no_sample (−1) never discards, but cannot be optimised away.
uniform int u_no_sample;

out vec4 frag_color;

void main() {
  if (gl_SampleID == u_no_sample) discard;
  frag_color = shade(v_color);
}

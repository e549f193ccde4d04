// SPDX-License-Identifier: MIT
// Unlit geometry (every vertex's lit 0: line art, flat pens): what shade.glsl's shade() gives it
// — mix(colour, lit, 0) is the colour exactly —, premultiplied, without the lighting's per
// fragment normalisations (llvmpipe runs both sides of a branch). With FLAT_PER_SAMPLE it runs
// per sample, as outline_front.frag does (gl_SampleID; the comparison never discards).
in vec4 v_color;
out vec4 frag_color;
#ifdef FLAT_PER_SAMPLE
uniform int u_no_sample;
#endif

void main() {
#ifdef FLAT_PER_SAMPLE
  if (gl_SampleID == u_no_sample) discard;
#endif
  frag_color = vec4(v_color.rgb * v_color.a, v_color.a);
}

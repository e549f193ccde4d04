// SPDX-License-Identifier: MIT
// Copies one sample of a multisampled layer (gl_SampleID: per sample) for depth peeling: each
// peeled layer goes under the accumulated ones (glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE)),
// then the accumulated translucency over the opaque scene (GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
uniform sampler2DMS u_layer;
out vec4 frag_color;

void main() { frag_color = texelFetch(u_layer, ivec2(gl_FragCoord.xy), gl_SampleID); }

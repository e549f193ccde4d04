// SPDX-License-Identifier: MIT
// The shading every lit mesh program shares (mesh.frag, peel.frag, outline.frag; each is
// compiled as "#version …" + this + its own main): Lambert + ambient (REFERENCE.md:
// s = ambient + diffuse·max(0, n·l)) plus a faint Blinn highlight; two-sided: the normal is
// turned towards the viewer, so open surfaces are lit on both sides.
in vec3 v_position;
in vec3 v_normal;
in vec4 v_color;
in float v_lit;

uniform vec3 u_light_dir;   // world, unit, towards the light
uniform vec3 u_view_dir;    // world, unit, from the scene towards the eye (orthographic)
uniform vec3 u_eye_pos;     // world (perspective)
uniform int u_perspective;  // 0 orthographic, 1 perspective
uniform vec3 u_shading;     // x ambient, y diffuse, z specular

vec3 to_eye_at(vec3 p) { return u_perspective != 0 ? normalize(u_eye_pos - p) : u_view_dir; }

// Premultiplied output: blending is glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
vec4 shade(vec4 color) {
  vec3 to_eye = to_eye_at(v_position);
  vec3 n = normalize(v_normal);
  if (dot(n, to_eye) < 0.0) n = -n;
  float lambert = max(dot(n, u_light_dir), 0.0);
  vec3 h = normalize(u_light_dir + to_eye);
  float x = max(dot(n, h), 0.0);  // x^48 by squaring: llvmpipe's pow() is a costly exp2/log2
  float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  float spec = u_shading.z * x16 * x16 * x16;
  vec3 lit = color.rgb * (u_shading.x + u_shading.y * lambert) + vec3(spec);
  return vec4(mix(color.rgb, lit, v_lit) * color.a, color.a);
}

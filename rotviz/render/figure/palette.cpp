// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/palette.hpp"

namespace rotviz::render {

namespace {
glm::vec3 rgb(int r, int g, int b) { return glm::vec3(r, g, b) / 255.0f; }
}  // namespace

Palette make_palette(const StyleOptions& style) {
  Palette p{};
  const bool dark = style.theme == Theme::dark;
  if (!dark) {
    p.background = {1.0f, 1.0f, 1.0f};
    p.ink = {0.15f, 0.15f, 0.15f};
    p.frame = {0.42f, 0.21f, 0.28f};
    p.body = {0.90f, 0.87f, 0.80f};
    p.body_accent = {0.78f, 0.52f, 0.36f};
    p.body_edge = {0.22f, 0.19f, 0.14f};
    p.ghost = {0.62f, 0.66f, 0.72f};
    p.ghost_edge = {0.18f, 0.21f, 0.27f};
    p.v0 = {0.00f, 0.16f, 0.56f};
    p.v1 = {0.60f, 0.02f, 0.02f};
    p.d_plus = {0.00f, 0.25f, 0.15f};
    p.d_minus = {0.14f, 0.00f, 0.16f};
    p.v0_star = {0.00f, 0.33f, 0.40f};
    p.v1_star = {0.49f, 0.15f, 0.29f};
    p.rhombus = {0.30f, 0.32f, 0.00f};
    p.path = {0.38f, 0.39f, 0.47f};
    p.drop = {0.25f, 0.25f, 0.27f};
    p.plane = {0.45f, 0.65f, 0.95f};
    p.plane_edge = {0.60f, 0.00f, 0.71f};
    p.section = {0.16f, 0.30f, 0.62f};
    p.plane_alpha = 0.35f;
    p.arc = {0.32f, 0.18f, 0.00f};
    p.c2 = {0.00f, 0.25f, 0.16f};
    p.c3 = {0.30f, 0.32f, 0.00f};
    p.compare = {0.16f, 0.00f, 0.17f};
  } else {
    p.background = {0.10f, 0.11f, 0.13f};
    p.ink = {0.88f, 0.88f, 0.90f};
    p.frame = {0.71f, 0.74f, 0.45f};
    p.body = {0.34f, 0.32f, 0.28f};
    p.body_accent = {0.50f, 0.32f, 0.22f};
    p.body_edge = {0.88f, 0.84f, 0.74f};
    p.ghost = {0.36f, 0.40f, 0.46f};
    p.ghost_edge = {0.72f, 0.76f, 0.82f};
    p.v0 = {0.26f, 0.77f, 1.00f};
    p.v1 = {1.00f, 0.61f, 0.38f};
    p.d_plus = {0.24f, 0.85f, 0.43f};
    p.d_minus = {1.00f, 0.56f, 0.98f};
    p.v0_star = {0.66f, 0.68f, 1.00f};
    p.v1_star = {1.00f, 0.59f, 0.63f};
    p.rhombus = {0.84f, 0.84f, 0.64f};
    p.path = {0.53f, 0.66f, 0.64f};
    p.drop = {0.66f, 0.66f, 0.70f};
    p.plane = {0.40f, 0.60f, 0.95f};
    p.plane_edge = {0.62f, 1.00f, 1.00f};
    p.section = {0.70f, 0.82f, 1.00f};
    p.plane_alpha = 0.30f;
    p.arc = {1.00f, 0.75f, 0.00f};
    p.c2 = {0.01f, 0.86f, 0.62f};
    p.c3 = {0.78f, 0.80f, 0.56f};
    p.compare = {0.95f, 1.00f, 0.00f};
  }
  if (style.colorblind_safe) {
    // Okabe–Ito for the four vectors of §2 (blue, vermillion, bluish green, reddish purple);
    // the rest chosen so that every pair stays ≥ 10 ΔE₀₀ apart under each simulated dichromacy
    // (tests/render/figure/color_science_test.cpp): orange φ next to vermillion v₁ is not.
    p.v0 = dark ? rgb(86, 180, 233) : rgb(0, 114, 178);  // sky blue on dark: blue is too dark there
    p.v1 = rgb(213, 94, 0);
    p.d_plus = rgb(0, 158, 115);
    p.d_minus = rgb(204, 121, 167);
    p.plane = dark ? rgb(0, 114, 178) : rgb(86, 180, 233);
    if (!dark) {
      p.arc = {0.40f, 0.20f, 0.00f};
      p.v1_star = {0.60f, 0.35f, 0.25f};
      p.v0_star = {0.00f, 0.20f, 0.45f};
      p.c2 = {0.65f, 0.65f, 1.00f};
      p.c3 = {0.45f, 0.35f, 0.45f};
      p.plane_edge = {0.05f, 0.10f, 0.20f};
      p.frame = {0.75f, 0.65f, 0.65f};
      p.rhombus = {0.25f, 0.30f, 0.25f};
      p.compare = {0.00f, 0.00f, 0.90f};
    } else {
      p.arc = {0.65f, 0.05f, 0.95f};
      p.v1_star = {0.95f, 0.65f, 0.35f};
      p.v0_star = {0.75f, 0.85f, 1.00f};
      p.c2 = {0.30f, 1.00f, 0.70f};
      p.c3 = {0.45f, 0.40f, 0.60f};
      p.plane_edge = {0.50f, 0.50f, 1.00f};
      p.frame = {0.35f, 0.45f, 0.45f};
      p.rhombus = {0.65f, 0.70f, 0.65f};
      p.compare = {1.00f, 0.85f, 0.00f};
    }
  }
  return p;
}

}  // namespace rotviz::render

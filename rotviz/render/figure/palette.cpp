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
    p.frame = {0.30f, 0.30f, 0.32f};
    p.body = {0.80f, 0.76f, 0.66f};
    p.body_accent = {0.78f, 0.52f, 0.36f};
    p.body_edge = {0.42f, 0.37f, 0.30f};
    p.ghost = {0.62f, 0.66f, 0.72f};
    p.ghost_edge = {0.60f, 0.63f, 0.68f};
    p.v0 = {0.12f, 0.35f, 0.85f};
    p.v1 = {0.85f, 0.18f, 0.15f};
    p.d_plus = {0.10f, 0.62f, 0.25f};
    p.d_minus = {0.62f, 0.20f, 0.75f};
    p.rhombus = {0.35f, 0.35f, 0.35f};
    p.path = {0.55f, 0.55f, 0.58f};
    p.drop = {0.45f, 0.45f, 0.48f};
    p.plane = {0.45f, 0.65f, 0.95f};
    p.plane_edge = {0.33f, 0.50f, 0.82f};
    p.section = {0.16f, 0.30f, 0.62f};
    p.plane_alpha = 0.35f;
    p.arc = {0.95f, 0.55f, 0.05f};
    p.c2 = {0.00f, 0.55f, 0.58f};
    p.c3 = {0.60f, 0.42f, 0.12f};
    p.compare = {0.05f, 0.55f, 0.60f};
  } else {
    p.background = {0.10f, 0.11f, 0.13f};
    p.ink = {0.88f, 0.88f, 0.90f};
    p.frame = {0.70f, 0.70f, 0.74f};
    p.body = {0.66f, 0.62f, 0.54f};
    p.body_accent = {0.80f, 0.52f, 0.36f};
    p.body_edge = {0.88f, 0.84f, 0.74f};
    p.ghost = {0.50f, 0.55f, 0.62f};
    p.ghost_edge = {0.52f, 0.56f, 0.62f};
    p.v0 = {0.35f, 0.60f, 1.00f};
    p.v1 = {1.00f, 0.40f, 0.36f};
    p.d_plus = {0.35f, 0.85f, 0.45f};
    p.d_minus = {0.82f, 0.50f, 0.95f};
    p.rhombus = {0.72f, 0.72f, 0.74f};
    p.path = {0.55f, 0.55f, 0.60f};
    p.drop = {0.62f, 0.62f, 0.66f};
    p.plane = {0.40f, 0.60f, 0.95f};
    p.plane_edge = {0.50f, 0.68f, 1.00f};
    p.section = {0.70f, 0.82f, 1.00f};
    p.plane_alpha = 0.30f;
    p.arc = {1.00f, 0.70f, 0.20f};
    p.c2 = {0.30f, 0.85f, 0.85f};
    p.c3 = {0.95f, 0.80f, 0.35f};
    p.compare = {0.30f, 0.82f, 0.85f};
  }
  if (style.colorblind_safe) {
    // Okabe–Ito: blue, vermillion, bluish green, reddish purple, orange, sky blue, yellow.
    p.v0 = rgb(0, 114, 178);
    p.v1 = rgb(213, 94, 0);
    p.d_plus = rgb(0, 158, 115);
    p.d_minus = rgb(204, 121, 167);
    p.arc = rgb(230, 159, 0);
    p.plane = rgb(86, 180, 233);
    p.plane_edge = dark ? rgb(120, 200, 240) : rgb(40, 130, 190);
    p.c2 = dark ? rgb(240, 228, 66) : rgb(0, 0, 0);
    p.c3 = dark ? rgb(86, 180, 233) : rgb(120, 120, 120);
    p.compare = dark ? rgb(240, 228, 66) : rgb(0, 158, 115);
    if (dark) {
      p.v0 = rgb(86, 180, 233);  // blue is too dark on a dark background; sky blue instead
      p.plane = rgb(0, 114, 178);
    }
  }
  return p;
}

}  // namespace rotviz::render

// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/palette.hpp"

namespace rotviz::render::figure {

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
    p.body = {0.94f, 0.92f, 0.87f};
    p.body_accent = {0.78f, 0.52f, 0.36f};
    p.body_edge = {0.14f, 0.12f, 0.08f};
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
    p.plane_alpha = 0.28f;
    p.arc = {0.32f, 0.18f, 0.00f};
    p.c2 = {0.00f, 0.25f, 0.16f};
    p.c3 = {0.30f, 0.32f, 0.00f};
    p.compare = {0.16f, 0.00f, 0.17f};
  } else {
    p.background = {0.10f, 0.11f, 0.13f};
    p.ink = {0.88f, 0.88f, 0.90f};
    p.frame = {0.71f, 0.74f, 0.45f};
    p.body = {0.27f, 0.255f, 0.23f};
    p.body_accent = {0.40f, 0.25f, 0.17f};
    p.body_edge = {0.88f, 0.84f, 0.74f};
    p.ghost = {0.36f, 0.40f, 0.46f};
    p.ghost_edge = {0.72f, 0.76f, 0.82f};
    p.v0 = {0.32f, 0.92f, 1.00f};
    p.v1 = {1.00f, 0.61f, 0.38f};
    p.d_plus = {0.24f, 0.85f, 0.43f};
    p.d_minus = {1.00f, 0.62f, 1.00f};
    p.v0_star = {0.62f, 0.66f, 1.00f};
    p.v1_star = {1.00f, 0.59f, 0.63f};
    p.rhombus = {0.84f, 0.84f, 0.64f};
    p.path = {0.53f, 0.66f, 0.64f};
    p.drop = {0.66f, 0.66f, 0.70f};
    p.plane = {0.40f, 0.60f, 0.95f};
    p.plane_edge = {0.00f, 0.64f, 0.88f};
    p.section = {0.70f, 0.82f, 1.00f};
    p.plane_alpha = 0.24f;
    p.arc = {1.00f, 0.75f, 0.00f};
    p.c2 = {0.01f, 0.86f, 0.62f};
    p.c3 = {0.78f, 0.80f, 0.56f};
    p.compare = {0.95f, 1.00f, 0.00f};
  }
  if (style.colorblind_safe) {
    // Started from Okabe–Ito (blue, vermillion, bluish green, reddish purple for the four vectors
    // of §2) and moved by a search until every pair of line colours that share a scene differs by
    // ΔE₀₀ ≥ 20 in normal vision and ≥ 12 under simulated deuteranopia, protanopia and tritanopia
    // (tests/app/scene_palette_test.cpp; one pair short, dark path/v₁ under tritanopia 11.8), with
    // each line's luminance bounded for 3:1 against the darkest (light) or brightest (dark) mean
    // of the pixels beside it over every scene and size of the layout matrix (light 0.05–0.16,
    // dark 0.26–0.54), and the trace (85 % of v₁) held too; the ink (ω, C, text) was free to move.
    p.plane = dark ? rgb(0, 114, 178) : rgb(86, 180, 233);
    if (!dark) {
      p.ink = {0.170f, 0.178f, 0.164f};
      p.frame = {0.296f, 0.071f, 0.981f};
      p.v0 = {0.003f, 0.000f, 0.371f};
      p.v1 = {0.374f, 0.280f, 0.000f};
      p.d_plus = {0.003f, 0.002f, 0.967f};
      p.d_minus = {0.375f, 0.259f, 0.488f};
      p.rhombus = {0.007f, 0.343f, 0.327f};
      p.path = {0.577f, 0.367f, 0.301f};
      p.plane_edge = {0.419f, 0.437f, 0.482f};
      p.arc = {0.559f, 0.000f, 0.277f};
      p.c2 = {0.565f, 0.050f, 0.942f};
      p.c3 = {0.099f, 0.287f, 0.518f};
      p.v0_star = {0.095f, 0.000f, 0.087f};
      p.v1_star = {0.282f, 0.105f, 0.009f};
    } else {
      p.ink = {0.806f, 0.794f, 0.811f};
      p.frame = {0.773f, 0.959f, 0.687f};
      p.v0 = {0.000f, 0.895f, 1.000f};
      p.v1 = {0.993f, 0.639f, 0.000f};
      p.d_plus = {1.000f, 0.892f, 0.668f};
      p.d_minus = {0.418f, 0.754f, 0.575f};
      p.rhombus = {0.881f, 1.000f, 0.911f};
      p.path = {1.000f, 0.418f, 0.385f};
      p.plane_edge = {0.505f, 0.560f, 0.547f};
      p.arc = {0.559f, 0.616f, 1.000f};
      p.c2 = {0.201f, 0.744f, 0.543f};
      p.c3 = {0.874f, 0.966f, 0.778f};
      p.v0_star = {0.770f, 0.588f, 0.740f};
      p.v1_star = {0.942f, 1.000f, 0.001f};
    }
  }
  return p;
}

}  // namespace rotviz::render::figure

// SPDX-License-Identifier: MIT
#pragma once
/// Colours of a figure, one per element, chosen by StyleOptions (theme × colour-blind-safe).
/// Display (sRGB) values. The main vectors keep shared/peers/REFERENCE.md's colours; the colour-
/// blind-safe palette starts from Okabe & Ito (2008), "Color Universal Design".
/// Measured (tests/render/figure/color_science_test.cpp, rotviz/render/figure/color_science.hpp):
/// the elements that can touch (kTouchingElements there) differ by ΔE₀₀ ≥ 20 in each palette, and
/// the colour-blind palette keeps them apart under simulated deuteranopia, protanopia and
/// tritanopia. Label text is not taken from here as is: readable_ink darkens or lightens it
/// for 4.5:1 against the background.

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::render::figure {

struct Palette {
  glm::vec3 background;
  glm::vec3 ink;          ///< axis ω, point C, text
  glm::vec3 frame;        ///< the triad F
  glm::vec3 body, body_accent, body_edge;
  glm::vec3 ghost, ghost_edge;
  glm::vec3 v0, v1, d_plus, d_minus;
  glm::vec3 v0_star, v1_star;  ///< the projections v₀*, v₁* onto D: paler kin of v₀, v₁
  glm::vec3 rhombus, path, drop;
  glm::vec3 plane, plane_edge, section;  ///< disc D, its rim, the curve where D cuts the body
  float plane_alpha;
  glm::vec3 arc, c2, c3;
  glm::vec3 compare;  ///< the second body of a path comparison
};

Palette make_palette(const StyleOptions& style);

}  // namespace rotviz::render::figure

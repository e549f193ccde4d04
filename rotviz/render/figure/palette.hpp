// SPDX-License-Identifier: MIT
#pragma once
/// Colours of a figure, one per element, chosen by StyleOptions (theme × colour-blind-safe).
/// Display (sRGB) values. Default light palette = shared/peers/REFERENCE.md's colours; the
/// colour-blind-safe one is Okabe & Ito (2008), "Color Universal Design".

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::render {

struct Palette {
  glm::vec3 background;
  glm::vec3 ink;          ///< axis ω, point C, text
  glm::vec3 frame;        ///< the triad F
  glm::vec3 body, body_accent, body_edge;
  glm::vec3 ghost, ghost_edge;
  glm::vec3 v0, v1, d_plus, d_minus;
  glm::vec3 rhombus, path, drop;
  glm::vec3 plane, plane_edge, section;  ///< disc D, its rim, the curve where D cuts the body
  float plane_alpha;
  glm::vec3 arc, c2, c3;
  glm::vec3 compare;  ///< the second body of a path comparison
};

Palette make_palette(const StyleOptions& style);

}  // namespace rotviz::render

// SPDX-License-Identifier: MIT
#pragma once
/// What hidden-surface removal hands the writers: 2-D items in painting order (first drawn
/// first), in framebuffer pixels, x right, y down. Painting them in order over the background is
/// the picture: every item is either visible or covered by an item painted after it.

#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include <optional>

#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/figure/panel_layout.hpp"
#include "rotviz/render/vector/vector_scene.hpp"

namespace rotviz::render::vector {

/// One fill: every ring filled together (non-zero winding), so rings that share an edge leave
/// no seam between them.
struct Fill {
  std::vector<std::vector<glm::dvec2>> rings;
  glm::vec4 color{0, 0, 0, 1};
  float seam_px = 0.0f;  ///< Polygon::seam_px
  std::uint32_t group = 0;
  figure::Element element = figure::Element::body;
};

/// One straight piece of a stroke. Round ends get a disc (an original polyline vertex: a round
/// join or cap); ends made by a cut or a dash stay butt.
struct Line {
  glm::dvec2 a{0}, b{0};
  glm::vec4 color{0, 0, 0, 1};
  float width_px = 1.0f;
  bool round_a = false, round_b = false;
  figure::Element element = figure::Element::body;
  /// A butt end that what is painted after covers, its own stroke included: a writer may draw
  /// it round (nothing of the cap shows) and so the whole line with one cap.
  bool covered_a = false, covered_b = false;
};

using DrawItem = std::variant<Fill, Line>;

struct DrawList {
  int width = 1, height = 1;  ///< framebuffer pixels
  glm::vec3 background{1, 1, 1};
  bool transparent_background = false;
  std::vector<DrawItem> items;
  std::vector<Label> labels;  ///< drawn above the picture (as the PNG's overlay draws them)
  /// The analysis panel (rotviz/render/vector/panel.hpp), drawn last: the figure's layout as
  /// received, its paths as items (box, brackets, eigenvalue circle) and its glyph runs as text
  /// (also with --latex: it is not a label).
  std::optional<figure::PanelLayout> panel_layout;
  std::vector<DrawItem> panel_items;
  /// What the panel says, and the corner of the figure it sits in (0 or 1 in x and y: left/top,
  /// right/bottom): the TikZ writer sets it as a matrix of its rows.
  std::optional<figure::PanelContent> panel;
  glm::vec2 panel_pivot{0, 0};
};

}  // namespace rotviz::render::vector

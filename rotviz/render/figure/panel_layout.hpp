// SPDX-License-Identifier: MIT
#pragma once
/// The panel laid out once, for every backend: the content of panel.hpp set in the label font
/// (STIX by default: italic letters, upright digits and words, as the notes and the labels) and
/// measured with its files through FreeType (font_metrics.hpp). The result is positioned glyph
/// runs and paths — the box, rules, matrix brackets, the eigenvalue circle, the timeline — which
/// rotviz/render/gl/overlay.cpp stamps with ImDrawList and rotviz/render/vector draws with cairo
/// or as SVG, neither measuring nor moving anything.
///
/// Forms: one column; blocks (the rows between gaps) in two or three columns side by side, which
/// a square or small image needs so that the panel stays a strip beside the figure; the compact
/// form (a small image): only the essential rows (PanelRow::essential), their first value, no
/// eigenvalue circle or caption, at most `max_rows` of them, the matrices the first to go. choose_panel_style picks the largest
/// legible form that keeps the panel within its share of the image.

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/glyph_run.hpp"
#include "rotviz/render/figure/panel.hpp"

namespace rotviz::render::figure {

/// The panel's colours in a theme (the box is 90 % opaque over the figure's background).
struct PanelColors {
  glm::vec4 background, border, text, muted;
};
PanelColors panel_colors(Theme theme);

/// How the panel is set: chosen once per figure (Figure::panel_style), used by every backend.
struct PanelStyle {
  float em_px = 14.0f;  ///< the text's em, framebuffer pixels
  int columns = 1;      ///< 1, 2 or 3
  bool compact = false;
  std::size_t max_rows = std::numeric_limits<std::size_t>::max();  ///< compact: essential rows kept
  bool matrices = true;  ///< compact: A (three lines) kept
  Theme theme = Theme::light;
  glm::vec3 arc{0.8f, 0.4f, 0.1f};            ///< the figure's arc colour (eigenvalue circle, timeline)
  std::string typeface = "STIXGeneral";        ///< the label font (StyleOptions::label_typeface)
  bool operator==(const PanelStyle&) const = default;
};

/// A stroked polyline or a filled polygon, framebuffer pixels.
struct PanelPath {
  std::vector<glm::vec2> points;
  bool closed = false;
  bool filled = false;  ///< a convex polygon, filled (else stroked `width` wide)
  float width = 1.0f;
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

struct PanelLayout {
  PanelStyle style;
  PanelColors colors;
  glm::vec2 origin{0.0f};  ///< the box's top-left corner
  glm::vec2 size{0.0f};    ///< the box's size
  std::vector<PanelPath> paths;  ///< painting order: the box's fill and border first
  std::vector<GlyphRun> runs;    ///< drawn after the paths
  /// Moves everything by `d` (whole pixels).
  void translate(glm::vec2 d);
};

/// The rows the panel shows in `style`, as its columns of blocks (the rows between gaps): the
/// compact form's essential rows with the value up to its first number, or all; the columns
/// balanced by the blocks' heights. What layout_panel draws, and the TikZ writer sets as a matrix.
std::vector<std::vector<std::vector<PanelRow>>> panel_columns(const PanelContent& content, const PanelStyle& style);

/// `content` laid out in `style`, its box's top-left corner at (0, 0).
PanelLayout layout_panel(const PanelContent& content, const PanelStyle& style);

/// The panel's largest share of the image area: 12 % for a wide image (aspect ≥ 1.5), 15 % for a
/// square or tall one: whatever the shape, the figure stays the picture's subject.
float panel_area_share(float width, float height);

/// Whether a panel of this size, set at this em, leaves the figure enough of the image
/// (overlay_panel_placement's test).
using PanelFits = std::function<bool(glm::vec2 size, float em_px)>;

/// The first style whose layout of `content` `fits`: one, two, then three columns with text from
/// `em_max` down to 3/4 of it; below that the largest text first down to `em_min`, in one, two or
/// three columns; then the compact form with fewer and fewer rows. nullopt when even one compact row does not fit.
std::optional<PanelStyle> choose_panel_style(const PanelContent& content, PanelStyle base, float em_max, float em_min,
                                             const PanelFits& fits);

}  // namespace rotviz::render::figure

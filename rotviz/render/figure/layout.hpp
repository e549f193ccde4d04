// SPDX-License-Identifier: MIT
#pragma once
/// The layout of a drawn figure, for users who place their own annotations and for tests
/// (`rotviz render --layout FILE.json`): where the figure's content, the panel and each
/// label are, whether a label's anchor is seen, and each label's contrast against what is
/// behind it. The parts that depend only on the Figure are computed here (CPU); a backend adds
/// what depends on its text and pixels (label boxes, the panel box, the local background).
///
/// Pixels: x right, y down from the top-left corner, boxes [x0, y0, x1, y1) (x1, y1 exclusive),
/// in the Figure's framebuffer pixels (scaled() turns them into output pixels).

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/labels.hpp"
#include "rotviz/render/figure/line_contrast.hpp"
#include "rotviz/render/figure/visibility.hpp"

namespace rotviz::render::figure {

/// WCAG 2.1 relative luminance of a display (sRGB) colour, components in [0, 1].
double relative_luminance(glm::vec3 srgb);
/// WCAG 2.1 contrast ratio (L_lighter + 0.05) / (L_darker + 0.05), in [1, 21].
double contrast_ratio(glm::vec3 srgb_a, glm::vec3 srgb_b);

/// The box of the figure's projected geometry — every primitive, with its line width, head or
/// radius; labels and the panel excluded — clamped to the picture. Empty when nothing projects
/// into the picture.
Rect content_box(const Figure& figure);

struct LabelLayoutReport {
  std::string text;
  Element element = Element::body;
  Rect box;                    ///< where the label (with its halo) is drawn; empty when not drawn
  glm::vec2 anchor{0.0f};      ///< the projected anchor
  bool anchor_visible = true;  ///< anchor_visible() of the anchor
  bool drawn = true;
  /// contrast_ratio of the label's colour against the mean luminance (linear light) of its
  /// local background: the pixels within the halo's radius of a glyph pixel, not on one, as
  /// they are before the text is drawn (figure, panel, halo); nullopt when not measured.
  std::optional<double> contrast;
  std::string reason;               ///< why not drawn: "hidden", "no_room"; empty when drawn
  std::optional<LabelLine> leader;  ///< its leader, when it has one (label_layout.hpp)
};

struct LayoutReport {
  int width = 0, height = 0;
  Rect content_box;
  std::optional<Rect> panel;
  std::vector<LabelLayoutReport> labels;  ///< Figure::labels order
  /// Each line-like element, in first-drawn order, with its line contrast (line_contrast.hpp;
  /// measured by the backend).
  std::vector<ElementLayoutReport> elements;
};

/// What the Figure alone says: size, content box, each label's text, element, anchor and its
/// visibility, each line-like element and whether it is seen (boxes, panel and contrasts are the
/// backend's).
LayoutReport figure_layout(const Figure& figure);

/// The report in pixels `factor` times smaller (framebuffer → output pixels: the supersample).
LayoutReport scaled(const LayoutReport& report, int factor);

}  // namespace rotviz::render::figure

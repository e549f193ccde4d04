// SPDX-License-Identifier: MIT
#pragma once
/// The contrast of a figure's lines (WCAG 2.1 non-text contrast, 1.4.11: ≥ 3:1): for
/// each line-like element (arrows, polylines, arcs — an axis, a vector, a projection, the
/// rhombus, a body's edges, D's rim), its pen colour against the mean luminance (linear light)
/// of the pixels just beside its visible parts, as the backend drew the figure before labels
/// and panel. Measured like a label's contrast (layout.hpp LabelLayoutReport::contrast), with
/// the line in place of the text; the layout report's `elements`.
///
/// Samples: points along each primitive every few pixels — an arrow's shaft, not its head (the
/// pixels beside a head are the head) — that no opaque surface hides (visibility.hpp); where a
/// line is behind a surface and has a hidden pen (Polyline::hidden) the hidden pen is the line's
/// colour there. Beside a sample: two pixels on each side, 1.5 and 3 output pixels past the
/// line's edge, along the screen normal of the line. The samples of an element in one colour
/// (v₀* and v₁* are two, a body's seen and hidden edges two) give one contrast: that colour
/// against the mean of their pixels; the element's is the lowest of its colours'.

#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/element.hpp"
#include "rotviz/render/figure/figure.hpp"

namespace rotviz::render::figure {

struct ElementLayoutReport {
  Element element = Element::body;
  /// Some part of one of its lines is seen (not hidden by an opaque body, inside the picture).
  bool drawn = false;
  std::optional<double> contrast;  ///< nullopt when not drawn, or not measured (no pixels)
};

/// A pixel of the drawn figure, straight-alpha sRGB in [0, 1], x right and y down from the
/// top-left corner in framebuffer pixels; (x, y) is always inside the picture.
using PixelAt = std::function<glm::vec4(int x, int y)>;

/// Each element with a line-like primitive, in first-drawn order, `drawn` from the figure alone
/// (no contrast).
std::vector<ElementLayoutReport> line_elements(const Figure& figure);

/// The same, with each drawn element's contrast measured on `pixel` (a transparent pixel is
/// composited over the palette's background, as a label's is).
std::vector<ElementLayoutReport> measure_line_contrast(const Figure& figure, const PixelAt& pixel);

}  // namespace rotviz::render::figure

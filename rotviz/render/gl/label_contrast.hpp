// SPDX-License-Identifier: MIT
#pragma once
/// The layout report's label contrast (rotviz/render/figure/layout.hpp LabelLayoutReport) measured
/// on the framebuffer an overlay pass draws into: a label's box read before its text and after.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/labels.hpp"

namespace rotviz::render::gl {

/// The pixels of a box (clamped to the frame), RGBA8 as GL stores them, rows bottom first.
struct BoxPixels {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::vector<std::uint8_t> px;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  const std::uint8_t* at(int x, int y) const { return px.data() + (static_cast<std::size_t>(y) * w() + x) * 4; }
};

/// `box` (framebuffer pixels, y down) read from the bound framebuffer of `width` × `height`.
BoxPixels read_box(const figure::Rect& box, int width, int height);

/// The WCAG contrast of `ink` against the local background of the text drawn between `before`
/// and `after` (the same box): the pixels within `halo_px` of a glyph pixel (one the text
/// changed), not on one, as they were before, in linear light, each composited over
/// `background` (a transparent figure is judged on its own background colour). None when the
/// box is empty or the text changed nothing.
std::optional<double> label_contrast(const BoxPixels& before, const BoxPixels& after, glm::vec3 ink, glm::vec3 background,
                                     float halo_px);

}  // namespace rotviz::render::gl

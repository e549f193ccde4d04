// SPDX-License-Identifier: MIT
#pragma once
/// The one pixel-rectangle type of the figure model: the framing's bands and the panel's reserve
/// (camera.hpp, figure.hpp), label boxes and obstacles (labels.hpp, where it is also `Rect`).

#include <glm/glm.hpp>

namespace rotviz::render::figure {

/// An axis-aligned rectangle of pixels, x right, y down from the top-left corner; min inclusive,
/// max exclusive.
struct PixelRect {
  glm::vec2 min{0.0f};
  glm::vec2 max{0.0f};
  float width() const { return max.x - min.x; }
  float height() const { return max.y - min.y; }
  bool empty() const { return !(max.x > min.x && max.y > min.y); }
  /// `p` strictly inside (not on an edge).
  bool contains(glm::vec2 p) const { return p.x > min.x && p.x < max.x && p.y > min.y && p.y < max.y; }
  /// `o` inside, edges included.
  bool contains(const PixelRect& o) const {
    return o.min.x >= min.x && o.min.y >= min.y && o.max.x <= max.x && o.max.y <= max.y;
  }
  /// Area of the intersection (0 when they only touch).
  float overlap_area(const PixelRect& o) const {
    const float w = glm::min(max.x, o.max.x) - glm::max(min.x, o.min.x);
    const float h = glm::min(max.y, o.max.y) - glm::max(min.y, o.min.y);
    return w > 0.0f && h > 0.0f ? w * h : 0.0f;
  }
  bool overlaps(const PixelRect& o) const { return overlap_area(o) > 0.0f; }
  PixelRect expanded(float d) const { return {min - glm::vec2(d), max + glm::vec2(d)}; }
};

}  // namespace rotviz::render::figure

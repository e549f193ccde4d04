// SPDX-License-Identifier: MIT
#pragma once
/// Which pieces of a body's outline no body surface can hide, decided on the CPU from the
/// figure model, so that the raster backend sends only the others through the hidden-line
/// shader (shaders/outline.frag), which reads the body surfaces' depth per sample and so runs
/// per sample.
///
/// outline.frag calls a sample of an outline's tube hidden when its depth is more than
/// outline_depth_bias() behind the nearest body surface there. A piece is in front when that
/// can happen at none of its samples: for every body triangle, over the screen rectangle that
/// holds the tube's projection (its capsule of `radius`, plus a rasteriser's snap), the
/// triangle's window depth (affine in screen space, so its least value over the clipped
/// polygon is at a vertex) plus the bias stays above a bound of the tube's own depth there
/// (outline_visibility.cpp derives the bounds).
/// Conservative: a piece it cannot place is left to the shader, never misplaced. Then the
/// shader would draw all of the piece's visible pen and none of its hidden pen, so the plain
/// program draws the first (per sample, as the shader does: the same pixels) and the second
/// is not drawn at all.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"

namespace rotviz::render {

/// The hidden-line shader's depth bias (window depth): twice the widest outline pen's radius
/// (an edge lying on its face is in front of it by up to its tube's radius).
float outline_depth_bias(const Figure& figure);

class OutlineVisibility {
 public:
  /// From every Surface of `figure` (opaque or translucent) and its camera.
  explicit OutlineVisibility(const Figure& figure);
  /// What counts of a tube of `radius` (world, `sides` sides) along `points` (a polyline,
  /// closed when `loop`): its front-most sample per pixel sample (a visible pen: the depth
  /// test keeps only that one) or every sample (a hidden pen, drawn at the hiding surface's
  /// depth).
  enum class Samples { front_most, all };
  /// None of those samples lies more than the bias behind a body surface.
  bool in_front(std::span<const glm::vec3> points, bool loop, float radius, int sides, Samples samples) const;

 private:
  struct ScreenTriangle {
    glm::vec3 v[3];  ///< pixels x, y and window depth
    glm::vec2 lo, hi;
  };
  bool segment_in_front(glm::vec3 a, glm::vec3 b, float radius, int sides, Samples samples) const;
  /// Pixels and window depth; false behind the eye (w ≤ 0).
  bool project(glm::vec3 world, glm::vec3& out) const;

  const Camera& camera_;
  glm::mat4 view_projection_;
  float bias_;
  bool behind_eye_ = false;  ///< a body vertex behind the eye: nothing is placed
  std::vector<ScreenTriangle> triangles_;
};

}  // namespace rotviz::render

// SPDX-License-Identifier: MIT
#pragma once
/// The hidden-line rule of a body's outline (Polyline::hidden) in window space — pixels x, y and
/// a depth z growing away from the eye — as a backend applies it to each straight piece of a
/// line: the piece is cut where it crosses the outline of an occluding polygon (a body's face)
/// or passes through it, and a part whose middle lies behind one by more than a tolerance (the line's own thickness
/// in depth: an edge lying on its face is not behind it) is hidden behind the nearest such
/// polygon, over which its hidden pen is then drawn. Everything is affine in window space
/// (depth included, under perspective too), so the cuts are exact.

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace rotviz::render::figure {

struct LineOccluder {
  std::vector<glm::dvec2> ring;  ///< the polygon's corners, pixels
  glm::dvec2 lo{0}, hi{0};       ///< their bounding box
  glm::dvec3 n{0};               ///< its plane in window space: dot(n, (x, y, z)) = d, n unit
  double d = 0;
  double z_at(glm::dvec2 p) const { return (d - n.x * p.x - n.y * p.y) / n.z; }
  bool contains(glm::dvec2 p) const;  ///< crossing number: inside the ring
};

/// The occluder of a planar polygon given in window space; none when it is seen edge-on
/// (it hides nothing) or degenerate.
std::optional<LineOccluder> line_occluder(std::span<const glm::dvec3> window_polygon);

/// A part [t0, t1] of a piece a–b (t along it in window space); `front` indexes the nearest
/// occluder that hides it, −1 when it is seen.
struct LineSpan {
  double t0 = 0, t1 = 1;
  int front = -1;
};

/// a–b cut at every crossing with an occluder's outline and wherever it passes through an
/// occluder's plane (moved back by the tolerance: a line piercing a face), each part classified
/// at its middle; neighbouring parts seen both or hidden behind one plane joined (`front` is
/// then the first part's occluder), and a part shorter than a
/// pixel given to its neighbour (no dots of the other pen). The spans cover [0, 1] in order.
std::vector<LineSpan> split_hidden_line(glm::dvec3 a, glm::dvec3 b, std::span<const LineOccluder> occluders,
                                        double tolerance);

}  // namespace rotviz::render::figure

// SPDX-License-Identifier: MIT
#pragma once
/// Polylines as cubic Bézier curves where they are smooth: D's rim of 128 corners, an arc, a dot
/// cut by D become a few curves (the TikZ writer's paths, written by hand-readable size).
///
/// Corners (a turn of more than 20°, or a segment three times its neighbour's length: a BSP cut
/// meeting the rim) stay corners; each smooth run between them is covered greedily by the
/// longest curves (Schneider 1990: tangents fixed by the neighbours, handle lengths by least
/// squares) that pass within `tol` of every corner of the run and stay within `tol` of the
/// polyline, joined with one tangent; what no curve fits stays straight.

#include <vector>

#include <glm/glm.hpp>

namespace rotviz::render::vector {

/// One step of a path from where the last one ended: a straight line to `to`, or a cubic
/// Bézier curve with control points c1, c2.
struct PathStep {
  glm::dvec2 c1{0}, c2{0}, to{0};
  bool curve = false;
};

struct CurvePath {
  glm::dvec2 start{0};  ///< a closed path starts at a corner where it has one
  std::vector<PathStep> steps;  ///< closed: the last ends at start
};

/// The polyline through pts (closed: back to its start) as lines and curves.
CurvePath fit_curves(const std::vector<glm::dvec2>& pts, bool closed, double tol);

}  // namespace rotviz::render::vector

// SPDX-License-Identifier: MIT
#pragma once
/// The outline of a fill's rings: pieces of one face that share edges (BSP fragments merged
/// back, rotviz/render/vector/hidden_surface.cpp) as the loops around them. The same region
/// under the non-zero rule, in a fraction of the points, and with no edge inside it, so no
/// viewer can anti-alias one.

#include <vector>

#include <glm/glm.hpp>

namespace rotviz::render::vector {

/// The directed edges of all rings, each split where another ring's corner lies on it, minus
/// the edges that two neighbours run along in opposite directions, joined into loops without
/// collinear corners. Rings of one orientation, as a face's pieces are; the rings unchanged
/// when the edges do not close into loops.
std::vector<std::vector<glm::dvec2>> fill_outline(const std::vector<std::vector<glm::dvec2>>& rings);

}  // namespace rotviz::render::vector

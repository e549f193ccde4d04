// SPDX-License-Identifier: MIT
#pragma once
/// Small world-space geometry the figure model and its backends share: a perpendicular and the
/// sampled points of a circular arc (the figure frames its camera on them, the raster backend
/// tessellates arcs with them).

#include <vector>

#include <glm/glm.hpp>

namespace rotviz::render::figure {

/// Any unit vector perpendicular to unit `d` (deterministic).
glm::vec3 any_perpendicular(glm::vec3 d);

/// n + 1 points of the arc centre + r(cos t·u + sin t·v), t from t0 to t1 (u ⟂ v, unit).
std::vector<glm::vec3> arc_points(glm::vec3 centre, glm::vec3 u, glm::vec3 v, float radius, float t0,
                                  float t1, int n);

}  // namespace rotviz::render::figure

// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/geometry.hpp"

#include <cmath>

namespace rotviz::render::figure {

glm::vec3 any_perpendicular(glm::vec3 d) {
  const glm::vec3 a = std::abs(d.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(d, a));
}

std::vector<glm::vec3> arc_points(glm::vec3 centre, glm::vec3 u, glm::vec3 v, float radius, float t0,
                                  float t1, int n) {
  std::vector<glm::vec3> pts;
  pts.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const float t = t0 + (t1 - t0) * static_cast<float>(i) / static_cast<float>(n);
    pts.push_back(centre + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  return pts;
}

}  // namespace rotviz::render::figure

// SPDX-License-Identifier: MIT
#include "rotviz/render/vector/rim.hpp"

#include <variant>

namespace rotviz::render::vector {

std::vector<DrawItem> rim_items(const std::vector<DrawItem>& items, glm::vec3 background, double rim_px) {
  std::vector<DrawItem> out;
  out.reserve(items.size());
  for (const DrawItem& item : items) {
    if (const Fill* f = std::get_if<Fill>(&item)) {
      Fill r = *f;
      r.color = glm::vec4(background, f->color.a);
      r.seam_px = static_cast<float>(2.0 * rim_px);  // the outline stroke, rim_px outside the face
      out.emplace_back(std::move(r));
      continue;
    }
    Line r = std::get<Line>(item);
    r.color = glm::vec4(background, r.color.a);
    r.width_px += static_cast<float>(2.0 * rim_px);
    r.round_a = r.round_b = true;
    out.emplace_back(r);
  }
  return out;
}

}  // namespace rotviz::render::vector

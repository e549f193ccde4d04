// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/covered_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotviz::render::gl {

WindowRect covered_region(std::span<const TriangleMesh* const> meshes, const glm::mat4& view_projection, int width,
                          int height, int margin_px) {
  const WindowRect full{0, 0, width, height};
  // Rows x, y and w of the view-projection: z does not bound the picture.
  const glm::vec4 rx(view_projection[0][0], view_projection[1][0], view_projection[2][0], view_projection[3][0]);
  const glm::vec4 ry(view_projection[0][1], view_projection[1][1], view_projection[2][1], view_projection[3][1]);
  const glm::vec4 rw(view_projection[0][3], view_projection[1][3], view_projection[2][3], view_projection[3][3]);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float lo_x = kInf, lo_y = kInf, hi_x = -kInf, hi_y = -kInf;
  bool any = false;
  for (const TriangleMesh* m : meshes) {
    if (m->indices.empty()) continue;
    any = true;
    for (const Vertex& v : m->vertices) {
      const glm::vec4 p(v.position, 1.0f);
      const float w = glm::dot(rw, p);
      // At or behind the eye the projected triangle is unbounded; also refuses NaN.
      if (!(w > 1e-6f)) return full;
      const float x = glm::dot(rx, p) / w, y = glm::dot(ry, p) / w;
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
      lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
  }
  if (!any) return {};
  if (!std::isfinite(lo_x) || !std::isfinite(lo_y) || !std::isfinite(hi_x) || !std::isfinite(hi_y)) return full;
  // NDC → window pixels, as glViewport(0, 0, width, height) maps them; clamped in float first,
  // so a vertex far off screen cannot overflow the int conversion.
  const float fw = static_cast<float>(width), fh = static_cast<float>(height), m = static_cast<float>(margin_px);
  auto to_px = [](float ndc, float size) { return (ndc * 0.5f + 0.5f) * size; };
  const float x0 = std::clamp(std::floor(to_px(lo_x, fw)) - m, 0.0f, fw);
  const float x1 = std::clamp(std::ceil(to_px(hi_x, fw)) + m, 0.0f, fw);
  const float y0 = std::clamp(std::floor(to_px(lo_y, fh)) - m, 0.0f, fh);
  const float y1 = std::clamp(std::ceil(to_px(hi_y, fh)) + m, 0.0f, fh);
  if (!(x1 > x0 && y1 > y0)) return {};  // entirely off screen
  return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0)};
}

}  // namespace rotviz::render::gl

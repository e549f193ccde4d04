// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/covered_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

std::vector<WindowRect> covered_cells(std::span<const TriangleMesh* const> meshes, const glm::mat4& view_projection,
                                      int width, int height, int margin_px, int cell_px) {
  const int cols = (width + cell_px - 1) / cell_px, rows = (height + cell_px - 1) / cell_px;
  std::vector<std::uint8_t> hit(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
  const float cell = static_cast<float>(cell_px), m = static_cast<float>(margin_px);
  const float fw = static_cast<float>(width), fh = static_cast<float>(height);
  bool any = false;
  std::vector<glm::vec2> px;  // the mesh's vertices in window pixels
  for (const TriangleMesh* mesh : meshes) {
    if (mesh->indices.empty()) continue;
    any = true;
    px.resize(mesh->vertices.size());
    for (std::size_t i = 0; i < px.size(); ++i) {
      const glm::vec4 c = view_projection * glm::vec4(mesh->vertices[i].position, 1.0f);
      if (!(c.w > 1e-6f)) return {{0, 0, width, height}};  // the projected triangle is unbounded; NaN too
      px[i] = {(c.x / c.w * 0.5f + 0.5f) * fw, (c.y / c.w * 0.5f + 0.5f) * fh};
      if (!std::isfinite(px[i].x) || !std::isfinite(px[i].y)) return {{0, 0, width, height}};
    }
    for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
      const glm::vec2 v[3] = {px[mesh->indices[t]], px[mesh->indices[t + 1]], px[mesh->indices[t + 2]]};
      const float lo_y = std::min({v[0].y, v[1].y, v[2].y}) - m, hi_y = std::max({v[0].y, v[1].y, v[2].y}) + m;
      const int r0 = static_cast<int>(std::clamp(std::floor(lo_y / cell), 0.0f, static_cast<float>(rows)));
      const int r1 = static_cast<int>(std::clamp(std::floor(hi_y / cell), -1.0f, static_cast<float>(rows - 1)));
      if (r0 == r1) {  // the grown triangle lies in one row of cells: its box is its extent there
        const float lo = std::min({v[0].x, v[1].x, v[2].x}) - m, hi = std::max({v[0].x, v[1].x, v[2].x}) + m;
        const int c0 = static_cast<int>(std::clamp(std::floor(lo / cell), 0.0f, static_cast<float>(cols)));
        const int c1 = static_cast<int>(std::clamp(std::floor(hi / cell), -1.0f, static_cast<float>(cols - 1)));
        if (c0 <= c1) std::fill_n(hit.begin() + r0 * cols + c0, c1 - c0 + 1, std::uint8_t{1});
        continue;
      }
      for (int r = r0; r <= r1; ++r) {
        // The triangle's x extent within the row's band grown by the margin: its vertices in
        // the band and its edges' crossings of the band's two edges.
        const float b0 = static_cast<float>(r) * cell - m, b1 = static_cast<float>(r + 1) * cell + m;
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int i = 0; i < 3; ++i) {
          const glm::vec2 p = v[i], q = v[(i + 1) % 3];
          if (p.y >= b0 && p.y <= b1) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
          for (const float b : {b0, b1}) {
            if ((p.y - b) * (q.y - b) >= 0.0f) continue;  // the edge does not cross y = b
            const float x = p.x + (b - p.y) * (q.x - p.x) / (q.y - p.y);
            lo = std::min(lo, x), hi = std::max(hi, x);
          }
        }
        if (!(lo <= hi)) continue;
        const int c0 = static_cast<int>(std::clamp(std::floor((lo - m) / cell), 0.0f, static_cast<float>(cols)));
        const int c1 = static_cast<int>(std::clamp(std::floor((hi + m) / cell), -1.0f, static_cast<float>(cols - 1)));
        if (c0 <= c1) std::fill_n(hit.begin() + r * cols + c0, c1 - c0 + 1, std::uint8_t{1});
      }
    }
  }
  std::vector<WindowRect> out;
  if (!any) return out;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols;) {
      if (!hit[static_cast<std::size_t>(r * cols + c)]) {
        ++c;
        continue;
      }
      const int c0 = c;
      while (c < cols && hit[static_cast<std::size_t>(r * cols + c)]) ++c;
      const int x0 = c0 * cell_px, y0 = r * cell_px;
      out.push_back({x0, y0, std::min(c * cell_px, width) - x0, std::min((r + 1) * cell_px, height) - y0});
    }
  }
  return out;
}

}  // namespace rotviz::render::gl

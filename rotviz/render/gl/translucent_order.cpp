// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/translucent_order.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rotviz/render/figure/bsp.hpp"

namespace rotviz::render::gl {

namespace {

using glm::dvec3;

/// A source triangle: what its pieces interpolate.
struct Source {
  const Vertex* v[3];
  double inv_w[3];  ///< 1 / clip w of each vertex (perspective-correct interpolation)
  glm::dvec2 px[3];  ///< window x, y of each vertex
  float alpha_factor;
};

}  // namespace

TriangleMesh back_to_front(std::span<const TranslucentPart> parts, const figure::Camera& camera,
                           TranslucentOrderStats* stats) {
  // Window space with depth scaled to the size of pixels, and the splitting tolerance, as the
  // vector backend's (rotviz/render/vector/hidden_surface.cpp): one tolerance for all three axes.
  const double size = std::max(camera.width, camera.height);
  const double z_scale = 4.0 * size, eps = 2e-5 * size;
  const glm::mat4 vp = camera.view_projection();

  std::vector<Source> sources;
  std::vector<figure::bsp::Poly> polys;
  for (const TranslucentPart& part : parts) {
    const TriangleMesh& m = *part.mesh;
    for (std::size_t k = 0; k + 2 < m.indices.size(); k += 3) {
      Source s{};
      figure::bsp::Poly poly{{}, static_cast<std::uint32_t>(sources.size())};
      glm::vec3 centre(0.0f), normal(0.0f);
      for (int i = 0; i < 3; ++i) {
        const Vertex& v = m.vertices[m.indices[k + static_cast<std::size_t>(i)]];
        s.v[i] = &v;
        s.inv_w[i] = 1.0 / static_cast<double>((vp * glm::vec4(v.position, 1.0f)).w);
        const glm::vec3 p = camera.to_pixel(v.position);
        s.px[i] = {p.x, p.y};
        poly.p.emplace_back(p.x, p.y, static_cast<double>(p.z) * z_scale);
        centre += v.position / 3.0f;
        normal += v.normal;
      }
      if (!(glm::length(figure::bsp::newell(poly.p)) > eps * eps)) continue;  // edge-on: covers no pixel
      // The shaders' test of a back face (peel.frag): the normal against the way to the eye.
      const glm::vec3 to_eye = camera.perspective ? camera.eye - centre : camera.to_eye;
      s.alpha_factor = glm::dot(normal, to_eye) < 0.0f ? part.back_alpha : 1.0f;
      sources.push_back(s);
      polys.push_back(std::move(poly));
    }
  }
  if (stats) stats->triangles_in = polys.size();

  TriangleMesh out;
  out.vertices.reserve(polys.size() * 3);
  out.indices.reserve(polys.size() * 3);
  const figure::bsp::Bsp tree(eps, std::move(polys), {});
  tree.paint(
      [&](const figure::bsp::Poly& piece) {
        const Source& s = sources[piece.source];
        const glm::dvec2 a = s.px[0], b = s.px[1], c = s.px[2];
        const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        const auto first = static_cast<std::uint32_t>(out.vertices.size());
        for (const dvec3& q : piece.p) {
          // Window-space barycentrics, then perspective-correct ones (each over clip w).
          const double l1 = ((q.x - a.x) * (c.y - a.y) - (q.y - a.y) * (c.x - a.x)) / area;
          const double l2 = ((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / area;
          double mu[3] = {(1.0 - l1 - l2) * s.inv_w[0], l1 * s.inv_w[1], l2 * s.inv_w[2]};
          const double sum = mu[0] + mu[1] + mu[2];
          Vertex v{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec4(0.0f), s.v[0]->lit};
          for (int i = 0; i < 3; ++i) {
            const auto f = static_cast<float>(mu[i] / sum);
            v.position += f * s.v[i]->position;
            v.normal += f * s.v[i]->normal;
            v.color += f * s.v[i]->color;
          }
          // The corners themselves exactly (no rounding of a piece that is the whole triangle).
          for (int i = 0; i < 3; ++i)
            if (q.x == s.px[i].x && q.y == s.px[i].y) v = *s.v[i];
          v.color.a *= s.alpha_factor;
          out.vertices.push_back(v);
        }
        for (std::uint32_t i = 2; i < piece.p.size(); ++i) out.add_triangle(first, first + i - 1, first + i);
      },
      [](const figure::bsp::Seg&) {});
  if (stats) stats->triangles_out = out.triangle_count();
  return out;
}

}  // namespace rotviz::render::gl

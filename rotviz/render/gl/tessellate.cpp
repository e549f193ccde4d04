// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

namespace rotviz::render {

namespace {

int tube_sides(Element e) { return e == Element::rhombus || e == Element::arc || e == Element::projections ? 8 : 6; }

int arc_segments(const Arc& a) {
  const bool path = a.element == Element::path;
  const float per_turn = path ? 160.0f : 128.0f;
  return std::max(path ? 4 : 8, static_cast<int>((a.t1 - a.t0) / 6.2831853f * per_turn));
}

float radius_of(const Pen& pen) { return 0.5f * pen.width.world; }

class Tessellator {
 public:
  explicit Tessellator(RasterMeshes& out) : out_(out) {}

  void operator()(const Surface& s) {
    TriangleMesh& m = s.translucent() ? out_.translucent : s.closed ? out_.opaque : out_.opaque_two_sided;
    if (&m == &out_.translucent) out_.back_alpha = s.back_alpha;
    const auto first = static_cast<std::uint32_t>(m.vertices.size());
    for (std::size_t i = 0; i < s.positions.size(); ++i) m.add_vertex(s.positions[i], s.normals[i], s.colors[i]);
    for (std::uint32_t i : s.indices) m.indices.push_back(first + i);
  }

  void operator()(const Polyline& l) {
    const float r = radius_of(l.pen);
    if (l.pen.dash) {  // each segment dashed on its own
      for (std::size_t i = 0; i + 1 < l.points.size(); ++i)
        add_dashed_tube(out_.opaque, l.points[i], l.points[i + 1], r, l.pen.dash->on.world, l.pen.dash->off.world,
                        l.pen.color, tube_sides(l.element));
      return;
    }
    add_tube(out_.opaque, l.points, r, l.pen.color, l.closed, tube_sides(l.element));
  }

  void operator()(const Arc& a) {
    const float r = radius_of(a.pen);
    const int n = arc_segments(a);
    if (!a.head) {
      add_tube(out_.opaque, arc_points(a.centre, a.u, a.v, a.radius, a.t0, a.t1, n), r, a.pen.color, a.closed,
               tube_sides(a.element));
      return;
    }
    // The stroke runs into the cone a fifth of the head's length (no seam); the cone's tip is at t1.
    const float head = a.head->length.world;
    const float t_head = a.t1 - head / a.radius;
    add_tube(out_.opaque, arc_points(a.centre, a.u, a.v, a.radius, a.t0, t_head + 0.2f * head / a.radius, n), r,
             a.pen.color, false, tube_sides(a.element));
    const glm::vec3 tip = a.centre + a.radius * (std::cos(a.t1) * a.u + std::sin(a.t1) * a.v);
    const glm::vec3 base = a.centre + a.radius * (std::cos(t_head) * a.u + std::sin(t_head) * a.v);
    add_cone(out_.opaque, base, tip, a.head->radius.world, a.pen.color, 20);
  }

  void operator()(const Arrow& a) {
    add_arrow(out_.opaque, a.from, a.to, ArrowStyle{radius_of(a.pen), a.head_radius.world, a.head_length.world},
              a.pen.color);
  }

  void operator()(const Dot& d) {
    const bool big = d.element == Element::fixed_point;
    add_sphere(out_.opaque, d.centre, d.radius.world, d.color, big ? 12 : 10, big ? 24 : 20);
  }

  void operator()(const Disc& d) {
    // One ring: the disc is drawn as one block between the far and near halves of the bodies
    // (translucent_in_draw_order), never sorted triangle by triangle; 128 segments as its rim.
    add_disc(out_.plane_disc, d.centre, d.normal, d.radius, d.color, d.lit ? 1.0f : 0.0f, 1, 128);
    out_.plane_normal = d.normal;
  }

 private:
  RasterMeshes& out_;
};

}  // namespace

RasterMeshes tessellate(const Figure& figure) {
  RasterMeshes out;
  Tessellator t(out);
  for (const Primitive& p : figure.primitives) std::visit(t, p);
  return out;
}

TriangleMesh translucent_in_draw_order(const RasterMeshes& meshes, const Camera& cam) {
  const bool has_plane = !meshes.plane_disc.indices.empty();
  const glm::vec3 n = meshes.plane_normal;
  auto depth_of = [&](glm::vec3 c) { return cam.perspective ? -glm::length(c - cam.eye) : glm::dot(c, cam.to_eye); };
  auto to_eye_at = [&](glm::vec3 c) { return cam.perspective ? cam.eye - c : cam.to_eye; };
  const float eye_side = has_plane ? (cam.perspective ? glm::dot(n, cam.eye) : glm::dot(n, cam.to_eye)) : 1.0f;

  struct Tri {
    Vertex v[3];
    float depth;
  };
  enum { far_back, far_front, near_back, near_front, kGroups };
  std::vector<Tri> groups[kGroups];
  auto classify = [&](const Vertex& a, const Vertex& b, const Vertex& c, bool near) {
    const glm::vec3 centre = (a.position + b.position + c.position) / 3.0f;
    const bool front = glm::dot(a.normal, to_eye_at(centre)) > 0.0f;
    Tri tri{{a, b, c}, depth_of(centre)};
    if (!front)  // the far wall of a glass body: fainter, so one layer reads as the body's tint
      for (Vertex& v : tri.v) v.color.a *= meshes.back_alpha;
    groups[(near ? 2 : 0) + (front ? 1 : 0)].push_back(tri);
  };
  auto lerp = [](const Vertex& a, const Vertex& b, float t) {
    Vertex v = a;
    v.position = a.position + t * (b.position - a.position);
    return v;
  };
  const TriangleMesh& m = meshes.translucent;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vertex* v[3] = {&m.vertices[m.indices[t]], &m.vertices[m.indices[t + 1]], &m.vertices[m.indices[t + 2]]};
    if (!has_plane) {
      classify(*v[0], *v[1], *v[2], true);
      continue;
    }
    // Side of D relative to the eye: > 0 near, ≤ 0 far. A vertex on D takes its neighbours' side.
    float d[3];
    for (int k = 0; k < 3; ++k) d[k] = glm::dot(n, v[k]->position) * (eye_side >= 0.0f ? 1.0f : -1.0f);
    const bool any_near = d[0] > 0 || d[1] > 0 || d[2] > 0, any_far = d[0] < 0 || d[1] < 0 || d[2] < 0;
    if (!(any_near && any_far)) {
      classify(*v[0], *v[1], *v[2], any_near);
      continue;
    }
    // Rotate so that vertex 0 is alone on its side, then cut the two edges from it.
    int lone = 0;
    for (int k = 0; k < 3; ++k) {
      const bool k_near = d[k] > 0, o1 = d[(k + 1) % 3] > 0, o2 = d[(k + 2) % 3] > 0;
      if (k_near != o1 && k_near != o2) lone = k;
    }
    const Vertex& a = *v[lone];
    const Vertex& b = *v[(lone + 1) % 3];
    const Vertex& c = *v[(lone + 2) % 3];
    const float da = d[lone], db = d[(lone + 1) % 3], dc = d[(lone + 2) % 3];
    const Vertex ab = lerp(a, b, da / (da - db)), ac = lerp(a, c, da / (da - dc));
    const bool a_near = da > 0;
    classify(a, ab, ac, a_near);
    classify(ab, b, c, !a_near);
    classify(ab, c, ac, !a_near);
  }
  TriangleMesh out;
  auto emit_group = [&](std::vector<Tri>& g) {
    std::stable_sort(g.begin(), g.end(), [](const Tri& x, const Tri& y) { return x.depth < y.depth; });
    for (const Tri& tri : g)
      for (const Vertex& vert : tri.v) {
        out.indices.push_back(static_cast<std::uint32_t>(out.vertices.size()));
        out.vertices.push_back(vert);
      }
  };
  emit_group(groups[far_back]);
  emit_group(groups[far_front]);
  if (has_plane) {  // the disc is flat: its triangles never overlap each other, no order needed
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), meshes.plane_disc.vertices.begin(), meshes.plane_disc.vertices.end());
    for (std::uint32_t i : meshes.plane_disc.indices) out.indices.push_back(base + i);
  }
  emit_group(groups[near_back]);
  emit_group(groups[near_front]);
  return out;
}

}  // namespace rotviz::render

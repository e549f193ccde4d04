// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/meshes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace rotviz::render {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;

float length2(glm::vec3 v) { return glm::dot(v, v); }

/// A ring of `sides` vertices around `centre` in the plane spanned by unit u, v.
std::uint32_t add_ring(TriangleMesh& m, glm::vec3 centre, glm::vec3 u, glm::vec3 v, float radius,
                       glm::vec4 color, int sides) {
  const auto first = static_cast<std::uint32_t>(m.vertices.size());
  for (int i = 0; i < sides; ++i) {
    const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(sides);
    const glm::vec3 dir = std::cos(t) * u + std::sin(t) * v;
    m.add_vertex(centre + radius * dir, dir, color);
  }
  return first;
}

void join_rings(TriangleMesh& m, std::uint32_t a, std::uint32_t b, int sides) {
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::uint32_t i = 0; i < s; ++i) {
    const std::uint32_t j = (i + 1) % s;
    m.add_triangle(a + i, a + j, b + j);
    m.add_triangle(a + i, b + j, b + i);
  }
}

// Caps close the ring at index `ring` (add_ring's vertices: counter-clockwise about u × v, the
// tube's direction). `forward`: the cap faces along u × v (the end of a tube), else against it
// (the start). Both reuse the ring's positions bit for bit, so the closed surface has no crack.

/// A flat cap (a fan from the centre) with its own normals (a crisp edge).
void add_flat_cap(TriangleMesh& m, std::uint32_t ring, int sides, glm::vec3 centre, glm::vec3 normal,
                  bool forward) {
  const glm::vec4 color = m.vertices[ring].color;
  const std::uint32_t c = m.add_vertex(centre, normal, color);
  const auto first = static_cast<std::uint32_t>(m.vertices.size());
  for (int i = 0; i < sides; ++i)
    m.add_vertex(m.vertices[ring + static_cast<std::uint32_t>(i)].position, normal, color);
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::uint32_t i = 0; i < s; ++i) {
    const std::uint32_t j = (i + 1) % s;
    if (forward) m.add_triangle(c, first + i, first + j);
    else m.add_triangle(c, first + j, first + i);
  }
}

/// A round cap: a hemisphere on the ring (centre, radius, `axis` its outward pole direction),
/// sharing the tube's last ring. Latitude steps of 45° (one ring between rim and pole) for a thin
/// tube, as round as the 4-ring sphere that used to end one, in 3 × sides triangles instead of
/// 8 × sides; 30° for an arrow's shaft (16 sides), whose tail is big enough at wide lines
/// for a 45° step to show as a chamfer in profile.
void add_dome(TriangleMesh& m, std::uint32_t ring, int sides, glm::vec3 centre, glm::vec3 axis, float radius,
              bool forward) {
  const glm::vec4 color = m.vertices[ring].color;
  const int steps = sides >= 12 ? 3 : 2;
  std::uint32_t below = ring;
  for (int k = 1; k < steps; ++k) {
    const float a = 1.57079633f * static_cast<float>(k) / static_cast<float>(steps);
    const auto next = static_cast<std::uint32_t>(m.vertices.size());
    for (int i = 0; i < sides; ++i) {
      const glm::vec3 dir = m.vertices[ring + static_cast<std::uint32_t>(i)].normal;  // radial, unit
      const glm::vec3 n = std::cos(a) * dir + std::sin(a) * axis;
      m.add_vertex(centre + radius * n, n, color);
    }
    if (forward) join_rings(m, below, next, sides);
    else join_rings(m, next, below, sides);
    below = next;
  }
  const std::uint32_t pole = m.add_vertex(centre + radius * axis, axis, color);
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::uint32_t i = 0; i < s; ++i) {
    const std::uint32_t j = (i + 1) % s;
    if (forward) m.add_triangle(below + i, below + j, pole);
    else m.add_triangle(below + j, below + i, pole);
  }
}

/// The two end rings of a tube run and the run's direction there.
struct RunEnds {
  std::uint32_t first_ring = 0, last_ring = 0;
  glm::vec3 first_tangent{0.0f}, last_tangent{0.0f};
};

/// One smooth run of a tube (no sharp corners inside), open at both ends unless `closed`.
RunEnds add_tube_run(TriangleMesh& m, std::span<const glm::vec3> p, float radius, glm::vec4 color, bool closed,
                     int sides) {
  RunEnds ends;
  const std::size_t n = p.size();
  if (n < 2) return ends;
  auto tangent = [&](std::size_t i) {
    glm::vec3 t;
    if (closed) {
      t = p[(i + 1) % n] - p[(i + n - 1) % n];
    } else if (i == 0) {
      t = p[1] - p[0];
    } else if (i == n - 1) {
      t = p[n - 1] - p[n - 2];
    } else {
      t = glm::normalize(p[i + 1] - p[i]) + glm::normalize(p[i] - p[i - 1]);
    }
    return glm::normalize(t);
  };
  glm::vec3 t = tangent(0);
  glm::vec3 u = any_perpendicular(t);
  std::uint32_t prev = 0;
  for (std::size_t i = 0; i < n; ++i) {
    t = tangent(i);
    u = u - glm::dot(u, t) * t;  // parallel transport of the frame along the curve
    u = length2(u) > 1e-12f ? glm::normalize(u) : any_perpendicular(t);
    const glm::vec3 v = glm::cross(t, u);
    const std::uint32_t ring = add_ring(m, p[i], u, v, radius, color, sides);
    if (i == 0) {
      ends.first_ring = ring;
      ends.first_tangent = t;
    } else {
      join_rings(m, prev, ring, sides);
    }
    prev = ring;
  }
  ends.last_ring = prev;
  ends.last_tangent = t;
  if (closed) join_rings(m, prev, ends.first_ring, sides);
  return ends;
}

/// An open run with round caps at both ends: a closed surface.
void add_capped_run(TriangleMesh& m, std::span<const glm::vec3> p, float radius, glm::vec4 color, int sides) {
  if (p.size() < 2) return;
  const RunEnds e = add_tube_run(m, p, radius, color, false, sides);
  add_dome(m, e.first_ring, sides, p.front(), -e.first_tangent, radius, false);
  add_dome(m, e.last_ring, sides, p.back(), e.last_tangent, radius, true);
}

}  // namespace

std::uint32_t TriangleMesh::add_vertex(glm::vec3 p, glm::vec3 n, glm::vec4 c, float lit) {
  vertices.push_back(Vertex{p, n, c, lit});
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

void TriangleMesh::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices.push_back(a);
  indices.push_back(b);
  indices.push_back(c);
}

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

void add_tube(TriangleMesh& m, std::span<const glm::vec3> points, float radius, glm::vec4 color, bool closed,
              int sides) {
  // Drop repeated points, then split at sharp corners (> 25°): each run is a smooth tube and a
  // sphere fills each corner, so a right-angle mark has clean corners and an arc stays smooth.
  std::vector<glm::vec3> p;
  for (const glm::vec3& q : points)
    if (p.empty() || length2(q - p.back()) > 1e-14f) p.push_back(q);
  if (p.size() < 2) return;
  if (closed && p.size() > 2) {
    // A closed curve sampled at t = 0 and t = 2π (arc_points) ends a rounding error away from
    // its start: drop that point, or the tube closes through a ring of needle triangles.
    float length = 0.0f;
    for (std::size_t i = 1; i < p.size(); ++i) length += glm::length(p[i] - p[i - 1]);
    const float tolerance = 1e-4f * length / static_cast<float>(p.size());
    if (length2(p.front() - p.back()) <= tolerance * tolerance) p.pop_back();
  }
  // Drop interior points where the line goes straight on (a body edge chained from 16 grid
  // segments): one ring per real bend, not 16 rings of triangles along a straight edge.
  if (p.size() > 2) {
    std::vector<glm::vec3> q{p.front()};
    for (std::size_t i = 1; i + 1 < p.size(); ++i)
      if (glm::dot(glm::normalize(p[i] - q.back()), glm::normalize(p[i + 1] - p[i])) < 0.999999f) q.push_back(p[i]);
    q.push_back(p.back());
    p = std::move(q);
  }
  const float cos_sharp = std::cos(glm::radians(25.0f));
  std::vector<std::size_t> corners;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const float c = glm::dot(glm::normalize(p[i] - p[i - 1]), glm::normalize(p[i + 1] - p[i]));
    if (c < cos_sharp) corners.push_back(i);
  }
  if (corners.empty()) {
    if (closed && p.size() > 2) add_tube_run(m, p, radius, color, true, sides);
    else add_capped_run(m, p, radius, color, sides);
    return;
  }
  // Each run between corners is capped by half spheres: at a corner the two caps and the runs
  // cover the whole ball a sphere used to fill, and every piece is a closed surface.
  std::size_t start = 0;
  corners.push_back(p.size() - 1);
  for (std::size_t c : corners) {
    add_capped_run(m, std::span<const glm::vec3>(p.data() + start, c - start + 1), radius, color, sides);
    start = c;
  }
  if (closed) {
    const glm::vec3 ends[2] = {p.back(), p.front()};
    add_capped_run(m, ends, radius, color, sides);
  }
}

void add_dashed_tube(TriangleMesh& m, glm::vec3 a, glm::vec3 b, float radius, float dash, float gap,
                     glm::vec4 color, int sides) {
  const float len = glm::length(b - a);
  if (len <= 0.0f || dash <= 0.0f) return;
  const glm::vec3 d = (b - a) / len;
  const glm::vec3 u = any_perpendicular(d), v = glm::cross(d, u);
  // Centre the pattern so both ends are dashes of equal length.
  const float period = dash + gap;
  const int count = std::max(1, static_cast<int>(std::floor((len + gap) / period)));
  const float used = static_cast<float>(count) * period - gap;
  float s = 0.5f * (len - used);
  for (int i = 0; i < count; ++i, s += period) {
    const float s0 = std::max(0.0f, s), s1 = std::min(len, s + dash);
    const glm::vec3 p0 = a + s0 * d, p1 = a + s1 * d;
    const std::uint32_t r0 = add_ring(m, p0, u, v, radius, color, sides);
    const std::uint32_t r1 = add_ring(m, p1, u, v, radius, color, sides);
    join_rings(m, r0, r1, sides);
    add_flat_cap(m, r0, sides, p0, -d, false);  // each dash a closed surface
    add_flat_cap(m, r1, sides, p1, d, true);
  }
}

void add_cone(TriangleMesh& m, glm::vec3 base, glm::vec3 tip, float radius, glm::vec4 color, int sides) {
  const float h = glm::length(tip - base);
  if (h <= 0.0f) return;
  const glm::vec3 d = (tip - base) / h;
  const glm::vec3 u = any_perpendicular(d), v = glm::cross(d, u);
  // Side: one apex vertex per segment so each facet has its own smooth normal.
  const auto s = static_cast<std::uint32_t>(sides);
  const auto ring = static_cast<std::uint32_t>(m.vertices.size());
  for (int i = 0; i < sides; ++i) {
    const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(sides);
    const glm::vec3 dir = std::cos(t) * u + std::sin(t) * v;
    const glm::vec3 n = glm::normalize(h * dir + radius * d);
    m.add_vertex(base + radius * dir, n, color);
  }
  for (std::uint32_t i = 0; i < s; ++i) {
    const float t = kTwoPi * (static_cast<float>(i) + 0.5f) / static_cast<float>(sides);
    const glm::vec3 dir = std::cos(t) * u + std::sin(t) * v;
    const std::uint32_t apex = m.add_vertex(tip, glm::normalize(h * dir + radius * d), color);
    m.add_triangle(ring + i, ring + (i + 1) % s, apex);
  }
  add_flat_cap(m, ring, sides, base, -d, false);
}

void add_sphere(TriangleMesh& m, glm::vec3 centre, float radius, glm::vec4 color, int rings, int segments) {
  rings = std::max(rings, 2);
  segments = std::max(segments, 3);
  // One vertex per pole and `segments` per latitude, the last column joined to the first: every
  // edge is shared by exactly two triangles (no duplicated seam a rounding error could open).
  const std::uint32_t north = m.add_vertex(centre + glm::vec3(0, 0, radius), {0, 0, 1}, color);
  const auto first = static_cast<std::uint32_t>(m.vertices.size());
  for (int r = 1; r < rings; ++r) {
    const float th = 3.14159265f * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s < segments; ++s) {
      const float ph = kTwoPi * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      m.add_vertex(centre + radius * n, n, color);
    }
  }
  const std::uint32_t south = m.add_vertex(centre - glm::vec3(0, 0, radius), {0, 0, -1}, color);
  const auto w = static_cast<std::uint32_t>(segments);
  auto at = [&](std::uint32_t r, std::uint32_t s) { return first + (r - 1) * w + s % w; };
  const auto last = static_cast<std::uint32_t>(rings - 1);
  for (std::uint32_t s = 0; s < w; ++s) {
    m.add_triangle(north, at(1, s), at(1, s + 1));
    for (std::uint32_t r = 1; r < last; ++r) {
      m.add_triangle(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      m.add_triangle(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
    m.add_triangle(at(last, s), south, at(last, s + 1));
  }
}

void add_arrow(TriangleMesh& m, glm::vec3 from, glm::vec3 to, const ArrowStyle& style, glm::vec4 color,
               int sides) {
  const float len = glm::length(to - from);
  if (len <= 1e-6f) return;
  const glm::vec3 d = (to - from) / len;
  const float head = std::min(style.head_length, 0.4f * len);
  const float head_r = style.head_radius * head / style.head_length;
  const glm::vec3 base = to - head * d;
  const glm::vec3 shaft[2] = {from, base + 0.2f * head * d};  // overlap into the cone: no seam
  const RunEnds e = add_tube_run(m, shaft, style.shaft_radius, color, false, sides);
  add_dome(m, e.first_ring, sides, from, -d, style.shaft_radius, false);
  add_flat_cap(m, e.last_ring, sides, shaft[1], d, true);  // closes the shaft (inside the cone)
  add_cone(m, base, to, head_r, color, sides + 8);
}

namespace {

/// Triangles of the convex polygon's vertices first + i (i in [i0, i1], its chord drawn) by
/// halving: (i0, mid, i1), then each half. n − 2 triangles, no vertex inside, no long sliver:
/// a centre fan's slivers each cross many of llvmpipe's tiles for the few pixels they cover
/// (the reference animation at 1280 × 720: 28 M instructions a frame more, of D's ~90 M).
void add_halving(TriangleMesh& m, std::uint32_t first, std::uint32_t n, std::uint32_t i0, std::uint32_t i1) {
  if (i1 - i0 < 2) return;
  const std::uint32_t mid = i0 + (i1 - i0) / 2;
  m.add_triangle(first + i0, first + mid, first + i1 % n);
  add_halving(m, first, n, i0, mid);
  add_halving(m, first, n, mid, i1);
}

}  // namespace

void add_disc(TriangleMesh& m, glm::vec3 centre, glm::vec3 normal, float radius, glm::vec4 color, float lit,
              int rings, int segments) {
  const glm::vec3 u = any_perpendicular(normal), v = glm::cross(normal, u);
  auto rim_point = [&](int s, float rr) {
    const float t = kTwoPi * static_cast<float>(s) / static_cast<float>(segments);
    return centre + rr * (std::cos(t) * u + std::sin(t) * v);
  };
  const auto seg = static_cast<std::uint32_t>(segments);
  if (rings <= 1) {  // drawn as one block (never sorted): the rim polygon alone, halved
    const auto first = static_cast<std::uint32_t>(m.vertices.size());
    for (int s = 0; s < segments; ++s) m.add_vertex(rim_point(s, radius), normal, color, lit);
    add_halving(m, first, seg, 0, seg / 2);
    add_halving(m, first, seg, seg / 2, seg);
    return;
  }
  const std::uint32_t c = m.add_vertex(centre, normal, color, lit);
  const auto first = static_cast<std::uint32_t>(m.vertices.size());
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s)
      m.add_vertex(rim_point(s, radius * static_cast<float>(r) / static_cast<float>(rings)), normal, color, lit);
  for (std::uint32_t s = 0; s < seg; ++s) m.add_triangle(c, first + s, first + (s + 1) % seg);
  for (std::uint32_t r = 1; r < static_cast<std::uint32_t>(rings); ++r)
    for (std::uint32_t s = 0; s < seg; ++s) {
      const std::uint32_t a = first + (r - 1) * seg + s, a1 = first + (r - 1) * seg + (s + 1) % seg;
      const std::uint32_t b = a + seg, b1 = a1 + seg;
      m.add_triangle(a, b, b1);
      m.add_triangle(a, b1, a1);
    }
}

// ---- bodies ---------------------------------------------------------------------------------

namespace {

void add_body_triangle(BodyGeometry& g, glm::vec3 a, glm::vec3 b, glm::vec3 c, std::uint8_t part) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const glm::vec3 nn = length2(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
  for (const glm::vec3& p : {a, b, c}) {
    g.indices.push_back(static_cast<std::uint32_t>(g.positions.size()));
    g.positions.push_back(p);
    g.normals.push_back(nn);
    g.part.push_back(part);
  }
}

/// A face of a box: origin o, edge vectors eu, ev (eu × ev = outward normal), n × n quads.
void add_grid_face(BodyGeometry& g, glm::vec3 o, glm::vec3 eu, glm::vec3 ev, int n, std::uint8_t part) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float a0 = static_cast<float>(i) / static_cast<float>(n), a1 = static_cast<float>(i + 1) / static_cast<float>(n);
      const float b0 = static_cast<float>(j) / static_cast<float>(n), b1 = static_cast<float>(j + 1) / static_cast<float>(n);
      const glm::vec3 p00 = o + a0 * eu + b0 * ev, p10 = o + a1 * eu + b0 * ev;
      const glm::vec3 p11 = o + a1 * eu + b1 * ev, p01 = o + a0 * eu + b1 * ev;
      add_body_triangle(g, p00, p10, p11, part);
      add_body_triangle(g, p00, p11, p01, part);
    }
}

void add_box(BodyGeometry& g, glm::vec3 half, int n, std::uint8_t plus_x_part, bool plus_z = true) {
  const float x = half.x, y = half.y, z = half.z;
  add_grid_face(g, {x, -y, -z}, {0, 2 * y, 0}, {0, 0, 2 * z}, n, plus_x_part);  // +x
  add_grid_face(g, {-x, -y, -z}, {0, 0, 2 * z}, {0, 2 * y, 0}, n, 0);           // -x
  add_grid_face(g, {-x, y, -z}, {0, 0, 2 * z}, {2 * x, 0, 0}, n, 0);            // +y
  add_grid_face(g, {-x, -y, -z}, {2 * x, 0, 0}, {0, 0, 2 * z}, n, 0);           // -y
  if (plus_z) add_grid_face(g, {-x, -y, z}, {2 * x, 0, 0}, {0, 2 * y, 0}, n, 0);  // +z
  add_grid_face(g, {-x, -y, -z}, {0, 2 * y, 0}, {2 * x, 0, 0}, n, 0);           // -z
}

/// The +z face of a box of half size `half` with a hole `inner` (4 corners counter-clockwise
/// seen from +z, inside the face): 4 quads from the face's corners to the hole's.
void add_face_around(BodyGeometry& g, glm::vec3 half, const glm::vec3 (&inner)[4]) {
  const float x = half.x, y = half.y, z = half.z;
  const glm::vec3 outer[4] = {{-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}};
  for (int k = 0; k < 4; ++k) {
    const int l = (k + 1) % 4;
    add_body_triangle(g, outer[k], outer[l], inner[l], 0);
    add_body_triangle(g, outer[k], inner[l], inner[k], 0);
  }
}

/// Triangle a, b, c split `levels` times into 4 (small triangles sort well against the disc).
void add_subdivided(BodyGeometry& g, glm::vec3 a, glm::vec3 b, glm::vec3 c, int levels, std::uint8_t part) {
  if (levels == 0) {
    add_body_triangle(g, a, b, c, part);
    return;
  }
  const glm::vec3 ab = 0.5f * (a + b), bc = 0.5f * (b + c), ca = 0.5f * (c + a);
  add_subdivided(g, a, ab, ca, levels - 1, part);
  add_subdivided(g, ab, b, bc, levels - 1, part);
  add_subdivided(g, ca, bc, c, levels - 1, part);
  add_subdivided(g, ab, bc, ca, levels - 1, part);
}

void finish(BodyGeometry& g) {
  g.radius = 0.0f;
  for (const glm::vec3& p : g.positions) g.radius = std::max(g.radius, glm::length(p));
  g.edges = feature_edges(g.positions, g.indices, 30.0f);
}

}  // namespace

BodyGeometry reference_box_body(int grid) {
  BodyGeometry g;
  add_box(g, {1.0f, 0.6f, 0.3f}, grid, 0);
  finish(g);
  return g;
}

BodyGeometry standard_body(int grid) {
  BodyGeometry g;
  const glm::vec3 half(1.0f, 0.6f, 0.3f);
  // Fin on +z near +x: a wedge in the xz-plane, 0.12 thick, vertical trailing edge at x = 0.9.
  const float t = 0.06f, z0 = half.z;
  const glm::vec3 f0(0.15f, 0, z0), f1(0.9f, 0, z0), f2(0.9f, 0, 0.78f);
  const glm::vec3 py(0, t, 0);
  // Opaque (grid 1): the box's +z face goes round the fin's foot and the fin's faces are whole,
  // so box and fin are one closed surface, every edge shared by two faces (the renderer culls
  // its back faces). Translucent: the full +z face under the fin and small fin triangles to sort.
  const bool closed = grid <= 1;
  const int side_levels = closed ? 0 : 3, end_levels = closed ? 0 : 2;
  add_box(g, half, grid, 1, !closed);
  if (closed) {
    const glm::vec3 foot[4] = {f0 - py, f1 - py, f1 + py, f0 + py};
    add_face_around(g, half, foot);
  }
  add_subdivided(g, f0 - py, f1 - py, f2 - py, side_levels, 1);  // -y side
  add_subdivided(g, f0 + py, f2 + py, f1 + py, side_levels, 1);  // +y side
  add_subdivided(g, f1 - py, f1 + py, f2 + py, end_levels, 1);   // trailing edge (+x)
  add_subdivided(g, f1 - py, f2 + py, f2 - py, end_levels, 1);
  add_subdivided(g, f0 - py, f2 - py, f2 + py, end_levels, 1);   // leading slope
  add_subdivided(g, f0 - py, f2 + py, f0 + py, end_levels, 1);
  finish(g);
  return g;
}

BodyGeometry mesh_body(const BodyMesh& mesh) {
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0 || mesh.indices.empty())
    throw std::invalid_argument("body mesh: positions and indices must come in threes, and not be empty");
  const std::size_t nv = mesh.positions.size() / 3;
  BodyGeometry g;
  auto at = [&](std::uint32_t i) {
    if (i >= nv)
      throw std::invalid_argument("body mesh: index " + std::to_string(i) + " out of range (" +
                                  std::to_string(nv) + " vertices)");
    return glm::vec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
  };
  for (std::size_t k = 0; k < mesh.indices.size(); k += 3)
    add_body_triangle(g, at(mesh.indices[k]), at(mesh.indices[k + 1]), at(mesh.indices[k + 2]), 0);
  finish(g);
  return g;
}

int body_grid(const BodyOptions& options) { return options.opacity >= 1.0f ? 1 : 16; }

BodyGeometry make_body(const BodyOptions& options) {
  switch (options.kind) {
    case BodyKind::standard: return standard_body(body_grid(options));
    case BodyKind::reference_box: return reference_box_body(body_grid(options));
    case BodyKind::mesh: return mesh_body(options.mesh);
  }
  throw std::invalid_argument("unknown body kind");
}

std::vector<std::pair<glm::vec3, glm::vec3>> feature_edges(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           float crease_deg) {
  float extent = 0.0f;
  for (const glm::vec3& p : positions) extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const float q = extent > 0.0f ? 1e5f / extent : 1.0f;  // weld positions closer than 1e-5·extent
  using Key = std::tuple<long, long, long>;
  auto key = [&](glm::vec3 p) {
    return Key{std::lround(p.x * q), std::lround(p.y * q), std::lround(p.z * q)};
  };
  // One entry per (triangle, edge), keyed by its welded end points; sorting brings the faces
  // of each edge together (a sort, not a map: this runs once per body but on ~10⁴ edges).
  struct HalfEdge {
    Key a, b;
    glm::vec3 pa, pb, n;
  };
  std::vector<HalfEdge> half;
  half.reserve(indices.size());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3 p[3] = {positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]};
    glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (length2(n) == 0.0f) continue;
    n = glm::normalize(n);
    for (int e = 0; e < 3; ++e) {
      HalfEdge h{key(p[e]), key(p[(e + 1) % 3]), p[e], p[(e + 1) % 3], n};
      if (h.b < h.a) {
        std::swap(h.a, h.b);
        std::swap(h.pa, h.pb);
      }
      half.push_back(h);
    }
  }
  std::stable_sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  const float cos_crease = std::cos(glm::radians(crease_deg));
  std::vector<std::pair<glm::vec3, glm::vec3>> out;
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i + 1;
    while (j < half.size() && half[j].a == half[i].a && half[j].b == half[i].b) ++j;
    if (j - i != 2 || glm::dot(half[i].n, half[i + 1].n) < cos_crease) out.emplace_back(half[i].pa, half[i].pb);
    i = j;
  }
  return out;
}

std::vector<std::vector<glm::vec3>> chain_segments(const std::vector<std::pair<glm::vec3, glm::vec3>>& segs) {
  float extent = 0.0f;
  for (const auto& [a, b] : segs)
    extent = std::max({extent, std::abs(a.x), std::abs(a.y), std::abs(a.z), std::abs(b.x), std::abs(b.y), std::abs(b.z)});
  const float q = extent > 0.0f ? 1e5f / extent : 1.0f;
  using Key = std::tuple<long, long, long>;
  auto key = [&](glm::vec3 p) { return Key{std::lround(p.x * q), std::lround(p.y * q), std::lround(p.z * q)}; };
  std::map<Key, std::vector<std::size_t>> at;  // end point -> segments touching it
  for (std::size_t i = 0; i < segs.size(); ++i) {
    at[key(segs[i].first)].push_back(i);
    at[key(segs[i].second)].push_back(i);
  }
  std::vector<bool> used(segs.size(), false);
  auto other_end = [&](std::size_t i, const Key& k) {
    return key(segs[i].first) == k ? segs[i].second : segs[i].first;
  };
  // Extend from point p through unused segments while the junction has exactly two segments.
  auto walk = [&](glm::vec3 p, std::vector<glm::vec3>& out) {
    for (;;) {
      const Key k = key(p);
      const auto& list = at[k];
      if (list.size() != 2) return;
      std::size_t next = segs.size();
      for (std::size_t i : list)
        if (!used[i]) next = i;
      if (next == segs.size()) return;
      used[next] = true;
      p = other_end(next, k);
      out.push_back(p);
    }
  };
  std::vector<std::vector<glm::vec3>> chains;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::vector<glm::vec3> fwd{segs[i].first, segs[i].second};
    walk(segs[i].second, fwd);
    std::vector<glm::vec3> back;
    walk(segs[i].first, back);
    std::vector<glm::vec3> chain(back.rbegin(), back.rend());
    chain.insert(chain.end(), fwd.begin(), fwd.end());
    chains.push_back(std::move(chain));
  }
  return chains;
}

std::vector<std::pair<glm::vec3, glm::vec3>> plane_section(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           glm::vec3 n) {
  std::vector<std::pair<glm::vec3, glm::vec3>> out;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3 p[3] = {positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]};
    // A vertex exactly on the plane counts as above it: each crossing is found exactly once.
    const float d[3] = {glm::dot(n, p[0]), glm::dot(n, p[1]), glm::dot(n, p[2])};
    glm::vec3 hits[2];
    int h = 0;
    for (int e = 0; e < 3 && h < 2; ++e) {
      const float da = d[e], db = d[(e + 1) % 3];
      if ((da < 0.0f) != (db < 0.0f)) {
        const float s = da / (da - db);
        hits[h++] = p[e] + s * (p[(e + 1) % 3] - p[e]);
      }
    }
    if (h == 2 && length2(hits[1] - hits[0]) > 0.0f) out.emplace_back(hits[0], hits[1]);
  }
  return out;
}

}  // namespace rotviz::render

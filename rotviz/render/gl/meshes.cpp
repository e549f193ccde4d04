// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/meshes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace rotviz::render::gl {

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
  glm::vec3 u = figure::any_perpendicular(t);
  std::uint32_t prev = 0;
  for (std::size_t i = 0; i < n; ++i) {
    t = tangent(i);
    u = u - glm::dot(u, t) * t;  // parallel transport of the frame along the curve
    u = length2(u) > 1e-12f ? glm::normalize(u) : figure::any_perpendicular(t);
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

std::vector<TubePiece> tube_pieces(std::span<const glm::vec3> points, bool closed) {
  // Drop repeated points, then split at sharp corners (> 25°): each run is a smooth tube and a
  // sphere fills each corner, so a right-angle mark has clean corners and an arc stays smooth.
  std::vector<glm::vec3> p;
  for (const glm::vec3& q : points)
    if (p.empty() || length2(q - p.back()) > 1e-14f) p.push_back(q);
  if (p.size() < 2) return {};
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
    const bool loop = closed && p.size() > 2;
    return {TubePiece{std::move(p), loop}};
  }
  // Each run between corners is capped by half spheres: at a corner the two caps and the runs
  // cover the whole ball a sphere used to fill, and every piece is a closed surface.
  std::vector<TubePiece> pieces;
  std::size_t start = 0;
  corners.push_back(p.size() - 1);
  for (std::size_t c : corners) {
    pieces.push_back({std::vector<glm::vec3>(p.begin() + static_cast<std::ptrdiff_t>(start),
                                             p.begin() + static_cast<std::ptrdiff_t>(c) + 1),
                      false});
    start = c;
  }
  if (closed) pieces.push_back({{p.back(), p.front()}, false});
  return pieces;
}

void add_tube_piece(TriangleMesh& m, const TubePiece& piece, float radius, glm::vec4 color, int sides) {
  if (piece.loop) add_tube_run(m, piece.points, radius, color, true, sides);
  else add_capped_run(m, piece.points, radius, color, sides);
}

void add_tube(TriangleMesh& m, std::span<const glm::vec3> points, float radius, glm::vec4 color, bool closed,
              int sides) {
  for (const TubePiece& piece : tube_pieces(points, closed)) add_tube_piece(m, piece, radius, color, sides);
}

void add_dashed_tube(TriangleMesh& m, glm::vec3 a, glm::vec3 b, float radius, float dash, float gap,
                     glm::vec4 color, int sides) {
  const float len = glm::length(b - a);
  if (len <= 0.0f || dash <= 0.0f) return;
  const glm::vec3 d = (b - a) / len;
  const glm::vec3 u = figure::any_perpendicular(d), v = glm::cross(d, u);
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
  const glm::vec3 u = figure::any_perpendicular(d), v = glm::cross(d, u);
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
  const glm::vec3 u = figure::any_perpendicular(normal), v = glm::cross(normal, u);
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

}  // namespace rotviz::render::gl

// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/body.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace rotviz::render::figure {

namespace {
float length2(glm::vec3 v) { return glm::dot(v, v); }
}  // namespace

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
  g.edges = feature_edges(g.positions, g.indices, 30.0f, &g.edge_normals);
}

}  // namespace

BodyGeometry reference_box_body(int grid) {
  BodyGeometry g;
  add_box(g, {1.0f, 0.6f, 0.3f}, grid, 0);
  finish(g);
  g.closed = true;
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
  g.closed = closed;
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

int body_grid(const BodyOptions&) { return 1; }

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
  return feature_edges(positions, indices, crease_deg, nullptr);
}

std::vector<std::pair<glm::vec3, glm::vec3>> feature_edges(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           float crease_deg,
                                                           std::vector<std::pair<glm::vec3, glm::vec3>>* normals) {
  if (normals) normals->clear();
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
    if (j - i != 2 || glm::dot(half[i].n, half[i + 1].n) < cos_crease) {
      out.emplace_back(half[i].pa, half[i].pb);
      if (normals) normals->emplace_back(half[i].n, j - i == 2 ? half[i + 1].n : -half[i].n);
    }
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

}  // namespace rotviz::render::figure

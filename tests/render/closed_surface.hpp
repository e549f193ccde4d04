// SPDX-License-Identifier: MIT
#pragma once
/// Checks that a triangle mesh is made of closed, outward-wound surfaces — what back-face
/// culling needs to remove only hidden triangles: vertices welded where their positions are
/// bit for bit equal (a gap of one ulp between "shared" vertices is a possible crack, so it
/// counts as open), then
///   - every edge a→b is matched by as many b→a (watertight and consistently oriented: each
///     edge of a single closed surface exactly once each way);
///   - every connected piece encloses a positive signed volume (outward, not inside out);
///   - no triangle has two welded vertices (degenerate), and each triangle's winding agrees with
///     its vertex normals (the shading side is the outside).

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/gl/meshes.hpp"

namespace rotviz::render::testing {

struct SurfaceReport {
  std::size_t triangles = 0;
  std::size_t pieces = 0;             ///< connected components (through welded vertices)
  std::size_t unmatched_edges = 0;    ///< directed edges a→b with count(a→b) ≠ count(b→a)
  std::size_t repeated_edges = 0;     ///< directed edges used more than once
  std::size_t degenerate = 0;         ///< triangles with two welded vertices
  std::size_t against_normals = 0;    ///< triangles wound against their vertex normals
  std::size_t inside_out_pieces = 0;  ///< pieces of signed volume ≤ 0
  double min_piece_volume = 0.0;

  /// One closed surface per piece, each edge exactly once each way.
  bool closed_and_outward() const {
    return triangles > 0 && unmatched_edges == 0 && degenerate == 0 && against_normals == 0 &&
           inside_out_pieces == 0;
  }
  std::string str() const {
    return std::to_string(triangles) + " triangles, " + std::to_string(pieces) + " pieces, " +
           std::to_string(unmatched_edges) + " unmatched edges, " + std::to_string(repeated_edges) +
           " repeated edges, " + std::to_string(degenerate) + " degenerate, " + std::to_string(against_normals) +
           " against their normals, " + std::to_string(inside_out_pieces) + " inside-out pieces (min volume " +
           std::to_string(min_piece_volume) + ")";
  }
};

inline SurfaceReport check_surface(const gl::TriangleMesh& m) {
  using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;
  auto key = [](glm::vec3 p) {
    // +0.0 and -0.0 are the same point.
    auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f == 0.0f ? 0.0f : f); };
    return Key{bits(p.x), bits(p.y), bits(p.z)};
  };
  std::map<Key, std::uint32_t> weld;
  std::vector<std::uint32_t> id(m.vertices.size());
  std::vector<glm::dvec3> pos;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto [it, fresh] = weld.try_emplace(key(m.vertices[i].position), static_cast<std::uint32_t>(pos.size()));
    if (fresh) pos.emplace_back(m.vertices[i].position);
    id[i] = it->second;
  }
  std::vector<std::uint32_t> parent(pos.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  SurfaceReport r;
  r.triangles = m.triangle_count();
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < r.triangles; ++t) {
    const std::uint32_t* v = &m.indices[3 * t];
    const std::uint32_t a = id[v[0]], b = id[v[1]], c = id[v[2]];
    if (a == b || b == c || c == a) {
      ++r.degenerate;
      continue;
    }
    ++edges[{a, b}];
    ++edges[{b, c}];
    ++edges[{c, a}];
    parent[find(a)] = find(b);
    parent[find(b)] = find(c);
    const glm::dvec3 n = glm::cross(pos[b] - pos[a], pos[c] - pos[a]);
    const glm::dvec3 vn(m.vertices[v[0]].normal + m.vertices[v[1]].normal + m.vertices[v[2]].normal);
    if (glm::dot(n, vn) <= 0.0) ++r.against_normals;
  }
  for (const auto& [e, count] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (back == edges.end() || back->second != count) ++r.unmatched_edges;
    if (count > 1) ++r.repeated_edges;
  }
  // Signed volume of each piece, about a point of the piece (well conditioned for a small one).
  std::map<std::uint32_t, std::pair<glm::dvec3, double>> volume;  // root -> (origin, volume)
  for (std::size_t t = 0; t < r.triangles; ++t) {
    const std::uint32_t* v = &m.indices[3 * t];
    const std::uint32_t a = id[v[0]], b = id[v[1]], c = id[v[2]];
    if (a == b || b == c || c == a) continue;
    auto& [origin, vol] = volume.try_emplace(find(a), pos[a], 0.0).first->second;
    vol += glm::dot(pos[a] - origin, glm::cross(pos[b] - origin, pos[c] - origin)) / 6.0;
  }
  r.pieces = volume.size();
  bool first = true;
  for (const auto& [root, ov] : volume) {
    if (ov.second <= 0.0) ++r.inside_out_pieces;
    r.min_piece_volume = first ? ov.second : std::min(r.min_piece_volume, ov.second);
    first = false;
  }
  return r;
}

/// A body's geometry (body coordinates) as a mesh, for check_surface.
inline gl::TriangleMesh mesh_of(const figure::BodyGeometry& g) {
  gl::TriangleMesh m;
  for (std::size_t i = 0; i < g.positions.size(); ++i) m.add_vertex(g.positions[i], g.normals[i], glm::vec4(1.0f));
  m.indices = g.indices;
  return m;
}

}  // namespace rotviz::render::testing

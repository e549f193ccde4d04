// SPDX-License-Identifier: MIT
#pragma once
/// The rigid body's geometry in body coordinates (C at the origin): the built-in bodies, a
/// user's mesh, its feature edges (the outline) and where a plane through C cuts it. The figure
/// poses it (rotviz/render/figure/figure.cpp) into a Surface and outline Polylines.

#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::render::figure {

/// A rigid body's geometry in body coordinates: flat-shaded triangles with a part index per
/// vertex (0 = main colour, 1 = accent colour) and its feature edges (for outlines).
struct BodyGeometry {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint8_t> part;
  std::vector<std::uint32_t> indices;
  std::vector<std::pair<glm::vec3, glm::vec3>> edges;
  /// The unit normals of the two faces meeting at edges[i] (n and −n for a boundary edge, so
  /// that it always counts as a silhouette): which edges are silhouettes in a view.
  std::vector<std::pair<glm::vec3, glm::vec3>> edge_normals;
  float radius = 0.0f;  ///< max |p| over positions (C is the origin)
  /// A closed surface: every edge shared by two triangles in opposite directions, wound
  /// counter-clockwise seen from outside (the box at any grid, the standard body at grid 1);
  /// false for the finer standard body (its fin stands open on the face) and a user's mesh.
  bool closed = false;
};

/// REFERENCE.md's box 2.0 × 1.2 × 0.6 centred at C, each face `grid` × `grid` quads (1: 12
/// triangles, what every body gets: the raster backend's depth peeling and the vector
/// backend's BSP order any triangles exactly, so a translucent body needs no finer grid for
/// sorting; llvmpipe's per-triangle cost made a 3072-triangle figure's draw 5× dearer).
BodyGeometry reference_box_body(int grid = 16);
/// The default body: the same plate with its +x face in the accent colour and a fin on the +z
/// face near +x, so that none of the box's three half-turn symmetries survives. With grid 1
/// (opaque) box and fin are one closed surface; with a finer grid the fin stands on the whole
/// +z face, its foot open (translucent bodies are never culled).
BodyGeometry standard_body(int grid = 16);
/// The face grid make_body uses: 1 (opaque or translucent).
int body_grid(const BodyOptions& options);
/// A user mesh (BodyMesh) with flat normals; throws std::invalid_argument on a bad index.
BodyGeometry mesh_body(const BodyMesh& mesh);
BodyGeometry make_body(const BodyOptions& options);  ///< with body_grid(options)

/// Edges where the two faces meet at more than `crease_deg`, and boundary edges.
std::vector<std::pair<glm::vec3, glm::vec3>> feature_edges(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           float crease_deg);
/// The same, with the two face normals of each edge (normals->size() == result.size()).
std::vector<std::pair<glm::vec3, glm::vec3>> feature_edges(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           float crease_deg,
                                                           std::vector<std::pair<glm::vec3, glm::vec3>>* normals);

/// Joins segments that share end points (within 1e-5 of the extent) into polylines, so an
/// outline is a few long tubes instead of many short ones. Deterministic order.
std::vector<std::vector<glm::vec3>> chain_segments(const std::vector<std::pair<glm::vec3, glm::vec3>>& segments);

/// Segments where the plane {x : n·x = 0} cuts the triangles (body coordinates in, same out).
std::vector<std::pair<glm::vec3, glm::vec3>> plane_section(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           glm::vec3 n);

}  // namespace rotviz::render::figure

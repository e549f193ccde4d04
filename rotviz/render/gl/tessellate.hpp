// SPDX-License-Identifier: MIT
#pragma once
/// The raster backend's view of a Figure: its primitives tessellated into the triangle meshes
/// the renderer draws (rotviz/render/gl/meshes.hpp) — lines into tubes, arrows into a tube and
/// a cone, dots into spheres, arcs into tubes along their sampled points, the disc into one
/// polygon — in the figure's drawing order, sorted into the passes.
///
/// Tessellation detail is the backend's choice, per element: tubes of the rhombus, the arc φ
/// and the drop lines get 8 sides, every other tube 6; arrows 16 (their cones 24); C's sphere
/// 12 × 24, the other dots 10 × 20; an arc max(min, ⌊sweep/2π · per turn⌋) segments (P's path:
/// 160 per turn, at least 4; the rest 128, at least 8); D's disc 128 rim vertices.

#include <glm/glm.hpp>

#include "rotviz/render/figure/camera.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/gl/meshes.hpp"

namespace rotviz::render {

struct RasterMeshes {
  /// Opaque, depth-tested and depth-written, drawn first: `opaque` holds closed surfaces only
  /// (meshes.hpp: outward counter-clockwise, each edge shared by two triangles in opposite
  /// directions), drawn with back faces culled; `opaque_two_sided` what may be open or of
  /// unknown winding (an opaque user mesh body), drawn without culling.
  TriangleMesh opaque;
  TriangleMesh opaque_two_sided;
  /// Translucent body and ghost (Surface::translucent, outward normals) and the translucent
  /// disc D. The renderer cuts the bodies along D's plane and draws, with depth test and no
  /// depth write: far side of D (back faces, then front faces), the disc, near side (back,
  /// front) — exact for a convex body, so D visibly passes through B.
  TriangleMesh translucent;
  float back_alpha = 1.0f;  ///< Surface::back_alpha of the translucent surfaces
  TriangleMesh plane_disc;
  glm::vec3 plane_normal{0.0f};  ///< unit ω when plane_disc is not empty (D passes through C)
};

RasterMeshes tessellate(const Figure& figure);

/// The translucent pass as one mesh in drawing order: body triangles that cross D are split
/// along it, then far side of D (back faces, then front faces), the disc, near side (back
/// faces, then front faces); inside each group farthest first by centroid depth, ties in mesh
/// order, so the order never depends on the sort implementation. Back faces get their alpha
/// × meshes.back_alpha (Surface::back_alpha). Exact for a convex body.
TriangleMesh translucent_in_draw_order(const RasterMeshes& meshes, const Camera& camera);

}  // namespace rotviz::render

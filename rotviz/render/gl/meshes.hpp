// SPDX-License-Identifier: MIT
#pragma once
/// CPU triangle geometry for figures: every primitive is appended, in world coordinates, to a
/// TriangleMesh that the renderer uploads as it is. Lines are tubes (core-profile GL has no wide
/// lines): the caller converts a width in output pixels into a world radius (Camera::world_per_pixel),
/// so a 3840×2160 figure and a 1280×720 one look alike.
///
/// Winding is counter-clockwise seen from outside. Every primitive below except add_disc is a
/// closed surface — each edge shared by exactly two of its triangles, in opposite directions —
/// so the renderer may cull its back faces: they are always hidden behind its front faces.
/// The shader lights both sides (it turns the normal towards the viewer), so an open surface
/// (a disc, a user's mesh) needs no back copy, only to be drawn without culling.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::render {

struct Vertex {
  glm::vec3 position;  ///< world
  glm::vec3 normal;    ///< world, unit
  glm::vec4 color;     ///< display (sRGB) colour, straight alpha
  float lit;           ///< 1: Lambert-lit; 0: flat colour (unlit)
};

struct TriangleMesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  ///< three per triangle

  std::size_t triangle_count() const { return indices.size() / 3; }
  void clear() {
    vertices.clear();
    indices.clear();
  }
  std::uint32_t add_vertex(glm::vec3 p, glm::vec3 n, glm::vec4 c, float lit = 1.0f);
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
};

/// Any unit vector perpendicular to unit `d` (deterministic).
glm::vec3 any_perpendicular(glm::vec3 d);

/// n + 1 points of the arc centre + r(cos t·u + sin t·v), t from t0 to t1 (u ⟂ v, unit).
std::vector<glm::vec3> arc_points(glm::vec3 centre, glm::vec3 u, glm::vec3 v, float radius, float t0,
                                  float t1, int n);

/// A tube of `radius` along a polyline (closed: last joins first), round-ish joints; an open
/// tube ends in half spheres.
void add_tube(TriangleMesh& m, std::span<const glm::vec3> points, float radius, glm::vec4 color,
              bool closed = false, int sides = 10);
/// A straight tube from a to b, dashed: dashes of `dash`, gaps of `gap` (world lengths), each
/// dash closed by flat caps.
void add_dashed_tube(TriangleMesh& m, glm::vec3 a, glm::vec3 b, float radius, float dash, float gap,
                     glm::vec4 color, int sides = 8);
void add_cone(TriangleMesh& m, glm::vec3 base, glm::vec3 tip, float radius, glm::vec4 color,
              int sides = 24);
void add_sphere(TriangleMesh& m, glm::vec3 centre, float radius, glm::vec4 color, int rings = 10,
                int segments = 20);

struct ArrowStyle {
  float shaft_radius;
  float head_radius;
  float head_length;  ///< shortened to at most 40 % of the arrow when the arrow is short
};
/// Shaft (tube) from `from` to the base of a cone whose tip is exactly at `to`. Nothing for a
/// zero-length arrow.
void add_arrow(TriangleMesh& m, glm::vec3 from, glm::vec3 to, const ArrowStyle& style, glm::vec4 color,
               int sides = 16);

/// A flat disc ⟂ unit `normal` (open: not to be culled), tessellated in `rings` × `segments`
/// (small triangles where they are to be sorted one by one against an intersecting body). With
/// rings = 1 (the figure's D, drawn as one block) only the rim's `segments` vertices, the
/// polygon triangulated by halving (no centre fan of long slivers).
void add_disc(TriangleMesh& m, glm::vec3 centre, glm::vec3 normal, float radius, glm::vec4 color,
              float lit, int rings = 10, int segments = 72);

/// A rigid body's geometry in body coordinates: flat-shaded triangles with a part index per
/// vertex (0 = main colour, 1 = accent colour) and its feature edges (for outlines).
struct BodyGeometry {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint8_t> part;
  std::vector<std::uint32_t> indices;
  std::vector<std::pair<glm::vec3, glm::vec3>> edges;
  float radius = 0.0f;  ///< max |p| over positions (C is the origin)
};

/// REFERENCE.md's box 2.0 × 1.2 × 0.6 centred at C, each face `grid` × `grid` quads (16: 3072
/// triangles, small enough to sort a translucent body well; 1: 12, for an opaque body, which the
/// depth buffer orders — llvmpipe's per-triangle cost made the reference figure's draw 5× dearer).
BodyGeometry reference_box_body(int grid = 16);
/// The default body: the same plate with its +x face in the accent colour and a fin on the +z
/// face near +x, so that none of the box's three half-turn symmetries survives. With grid 1
/// (opaque) box and fin are one closed surface; with a finer grid the fin stands on the whole
/// +z face, its foot open (translucent bodies are never culled).
BodyGeometry standard_body(int grid = 16);
/// The face grid make_body uses: 1 for an opaque body, 16 for a translucent one.
int body_grid(const BodyOptions& options);
/// A user mesh (BodyMesh) with flat normals; throws std::invalid_argument on a bad index.
BodyGeometry mesh_body(const BodyMesh& mesh);
BodyGeometry make_body(const BodyOptions& options);  ///< with body_grid(options)

/// Edges where the two faces meet at more than `crease_deg`, and boundary edges.
std::vector<std::pair<glm::vec3, glm::vec3>> feature_edges(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           float crease_deg);

/// Joins segments that share end points (within 1e-5 of the extent) into polylines, so an
/// outline is a few long tubes instead of many short ones. Deterministic order.
std::vector<std::vector<glm::vec3>> chain_segments(const std::vector<std::pair<glm::vec3, glm::vec3>>& segments);

/// Segments where the plane {x : n·x = 0} cuts the triangles (body coordinates in, same out).
std::vector<std::pair<glm::vec3, glm::vec3>> plane_section(const std::vector<glm::vec3>& positions,
                                                           const std::vector<std::uint32_t>& indices,
                                                           glm::vec3 n);

}  // namespace rotviz::render

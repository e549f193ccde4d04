// SPDX-License-Identifier: MIT
#pragma once
/// The raster backend's triangle geometry: every tessellated primitive is appended, in world coordinates, to a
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

#include "rotviz/render/figure/geometry.hpp"

namespace rotviz::render::gl {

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

/// A tube of `radius` along a polyline (closed: last joins first), round-ish joints; an open
/// tube ends in half spheres.
void add_tube(TriangleMesh& m, std::span<const glm::vec3> points, float radius, glm::vec4 color,
              bool closed = false, int sides = 10);
/// The pieces add_tube draws a polyline as: smooth runs between its sharp corners, each capped
/// by half spheres, or one smooth closed loop. add_tube is add_tube_piece of each, in order (a
/// caller may send pieces to different meshes: renderer.cpp's outlines).
struct TubePiece {
  std::vector<glm::vec3> points;
  bool loop = false;  ///< a closed smooth run, no caps
};
std::vector<TubePiece> tube_pieces(std::span<const glm::vec3> points, bool closed);
void add_tube_piece(TriangleMesh& m, const TubePiece& piece, float radius, glm::vec4 color, int sides = 10);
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

}  // namespace rotviz::render::gl

// SPDX-License-Identifier: MIT
#pragma once
/// The semantic primitives of a Figure, in world coordinates (frame F, C at the origin): what is
/// drawn, not how. A backend turns them into its own marks — rotviz/render/gl tessellates lines
/// into tubes and arrowheads into cones; a vector backend strokes lines with real widths and
/// dash patterns and fills arrowheads as polygons.
///
/// Sizes. Lines, arrowheads and dots keep their size in pixels at any output size, so each size
/// is a Length: framebuffer pixels (output pixels × supersample) at the target depth, and the
/// same length in world units there (px × Camera::world_per_pixel, computed once by the model,
/// so that every backend that builds world geometry gets the same float). Under a perspective
/// camera a world size looks smaller farther away, a pixel size does not: a backend picks one.
/// Colours are display (sRGB) values with straight alpha; an element fading in (staged
/// animations) already has its colour mixed towards the background (opaque parts) or its alpha
/// scaled (translucent parts).
/// Order. Figure::primitives is in drawing order: where two opaque primitives are at the same
/// depth the later one wins (the raster backend's depth test is GL_LEQUAL).

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/element.hpp"

namespace rotviz::render::figure {

/// A length drawn at a fixed pixel size: `px` framebuffer pixels at the target depth, `world`
/// the same length in world units there.
struct Length {
  float px = 0.0f;
  float world = 0.0f;
};

/// A dash pattern: dashes of `on`, gaps of `off`, centred on the line so that both ends are
/// dashes of equal length (count = max(1, ⌊(L + off)/(on + off)⌋) dashes on a line of length L).
struct Dash {
  Length on, off;
};

/// How a line is stroked.
struct Pen {
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
  Length width;               ///< full width (a tube's radius is width.world / 2)
  std::optional<Dash> dash;   ///< nullopt: solid
};

/// What a line is in the figure: lets a backend follow the textbooks' drawing conventions (hidden
/// outline edges lighter or dashed) without guessing from colours.
enum class LineRole {
  line,     ///< a line of the construction (rhombus sides, P's path, …)
  outline,  ///< a body's feature edge (silhouette or crease: see Polyline::hidden)
  section,  ///< where the plane D cuts the body
  rim,      ///< the edge of the disc D
  trace,    ///< the part of P's path travelled so far (animation frames)
  drop,     ///< a drop line P → P* onto D (dashed)
  mark,     ///< the right-angle mark of d⁺ ⟂ d⁻
};

/// A polyline through `points` (closed: the last joins the first). Round joins and caps.
///
/// Hidden-line convention (a body's outline, as textbooks draw it): where a part of the line lies behind a
/// body's surface (any Surface, opaque or translucent; not the disc D) it is drawn with
/// `hidden` instead of `pen` — lighter and thinner, solid — over the surface that hides it, as
/// a textbook shows the far edges of a solid. Without `hidden` the line is simply hidden by
/// opaque surfaces and seen through translucent ones.
struct Polyline {
  Element element;
  LineRole role = LineRole::line;
  std::vector<glm::vec3> points;
  bool closed = false;
  Pen pen;
  std::optional<Pen> hidden = std::nullopt;
  /// false: drawn in its flat colour, unshaded (a halo in the background's colour).
  bool lit = true;
};

/// The arc centre + radius (cos t · u + sin t · v), t from t0 to t1 (u ⟂ v, unit; t1 > t0, the
/// positive sense about u × v). `closed`: a whole circle (t1 − t0 = 2π). With a head, the arc
/// ends in an arrowhead whose tip is exactly at t1: the stroke stops inside the head.
struct Arc {
  Element element;
  LineRole role = LineRole::line;
  glm::vec3 centre{0.0f};
  glm::vec3 u{1, 0, 0}, v{0, 1, 0};
  float radius = 1.0f;  ///< world
  float t0 = 0.0f, t1 = 0.0f;
  bool closed = false;
  Pen pen;
  struct Head {
    Length length;  ///< along the arc, from its base to the tip at t1
    Length radius;  ///< half the width of the head's base
  };
  std::optional<Head> head;
};

/// An arrow from `from` to `to`: a shaft stroked with `pen`, then a head (a cone in 3D, a
/// filled triangle in a picture) whose tip is exactly at `to`. The head is shortened to at
/// most 40 % of the arrow, its radius with it. Backends draw nothing for a zero-length arrow.
struct Arrow {
  Element element;
  glm::vec3 from{0.0f}, to{0.0f};
  Pen pen;
  Length head_radius;
  Length head_length;
};

/// A point marker (C, P₀, P₁): a sphere in 3D, a filled circle in a picture.
struct Dot {
  Element element;
  glm::vec3 centre{0.0f};
  Length radius;
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

/// A flat disc ⟂ unit `normal` through `centre` (the plane D): open, seen from both sides,
/// translucent when color.a < 1, unlit (flat colour) unless `lit`. Its rim is a separate Arc.
/// Where it passes through a translucent or opaque body, the body's part behind the disc is
/// seen through it (tinted by it) and the part in front is not: exact hidden-surface order,
/// which the raster backend gets by cutting translucent bodies along the disc's plane.
struct Disc {
  Element element;
  glm::vec3 centre{0.0f};
  glm::vec3 normal{0, 0, 1};
  float radius = 1.0f;  ///< world
  glm::vec4 color{1.0f};
  bool lit = false;
};

/// A triangle mesh (a body): flat-shaded, one vertex per triangle corner.
/// `closed`: every edge is shared by exactly two of its triangles in opposite directions and
/// the winding is counter-clockwise seen from outside, so back faces are always hidden behind
/// front faces (a raster backend may cull them); false for an open surface or one of unknown
/// winding (a user's mesh), which is seen from both sides.
/// Translucent (some alpha < 1): a backend composites it with the other translucent surfaces
/// and the disc in depth order; back faces (the far walls seen through the body) are drawn at
/// alpha × `back_alpha`, so that a glass body reads as one tinted solid whose far walls show.
struct Surface {
  Element element;
  std::vector<glm::vec3> positions;  ///< world
  std::vector<glm::vec3> normals;    ///< world, unit, one per position (the face's normal)
  std::vector<glm::vec4> colors;     ///< one per position
  std::vector<std::uint32_t> indices;  ///< three per triangle
  bool closed = false;
  float back_alpha = 1.0f;
  bool lit = true;  ///< false: flat colours, no shading (tests compare against exact compositing)
  bool translucent() const {
    for (const glm::vec4& c : colors)
      if (c.a < 1.0f) return true;
    return false;
  }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

using Primitive = std::variant<Surface, Polyline, Arc, Arrow, Dot, Disc>;

/// The element a primitive belongs to.
inline Element element_of(const Primitive& p) {
  return std::visit([](const auto& x) { return x.element; }, p);
}

}  // namespace rotviz::render::figure

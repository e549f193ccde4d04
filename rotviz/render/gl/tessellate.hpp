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

namespace rotviz::render::gl {

struct RasterMeshes {
  /// Opaque, depth-tested and depth-written, drawn first: `opaque` holds closed surfaces only
  /// (meshes.hpp: outward counter-clockwise, each edge shared by two triangles in opposite
  /// directions), drawn with back faces culled; `opaque_two_sided` what may be open or of
  /// unknown winding (an opaque user mesh body), drawn without culling.
  TriangleMesh opaque;
  std::size_t opaque_body_indices = 0;  ///< the first indices of `opaque`: its body surfaces
  TriangleMesh opaque_two_sided;        ///< body surfaces only
  /// Lines with a hidden-line pen (Polyline::hidden: a body's outline), opaque: `outline` the
  /// tubes of their pens, drawn where they are in front of every body surface;
  /// `outline_hidden` the thinner tubes of their hidden pens, drawn where they lie behind one,
  /// over it (rotviz/render/gl/shaders/outline.frag).
  TriangleMesh outline;
  TriangleMesh outline_hidden;
  /// With translucent bodies, the outlines cut on the CPU where a body surface hides them
  /// (outline_visibility.hpp): `outline_front` the seen runs' tubes, drawn per sample by the
  /// plain program (shaders/outline_front.frag); `outline_hidden_flat` the hidden runs' hidden
  /// pen, laid onto the surface hiding them, drawn by the plain program. The hidden-line shader
  /// then draws nothing (`outline`, `outline_hidden` and `body_depth` stay empty) unless the
  /// cut could not be made (a body vertex behind the eye, a dashed hidden pen).
  TriangleMesh outline_front;
  TriangleMesh outline_hidden_flat;
  /// Every Surface (opaque or translucent): the depth of the nearest body surface per sample,
  /// which tells the outline's hidden parts from its visible ones. Filled only when
  /// outline or outline_hidden is not empty.
  TriangleMesh body_depth;
  /// Translucent bodies and ghost (Surface::translucent, outward normals), in any order: the
  /// renderer composites them with the disc by depth peeling, exact per sample wherever they
  /// cross each other or D. Back faces are drawn at alpha × back_alpha.
  TriangleMesh translucent;
  float back_alpha = 1.0f;  ///< Surface::back_alpha of the translucent surfaces
  /// The translucent disc D (open: its back is not fainter). Alone, it is one flat layer, blended
  /// in one pass without peeling.
  TriangleMesh plane_disc;
  glm::vec3 plane_normal{0.0f};  ///< unit ω when plane_disc is not empty (D passes through C)
};

/// `place_outlines` off: every outline piece goes to `outline` and `outline_hidden` (tests
/// compare the two).
RasterMeshes tessellate(const figure::Figure& figure, bool place_outlines = true);

}  // namespace rotviz::render::gl

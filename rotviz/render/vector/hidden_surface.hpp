// SPDX-License-Identifier: MIT
#pragma once
/// Exact hidden-surface removal for a vector picture: a BSP tree (Fuchs, Kedem & Naylor 1980)
/// over the polygons after projection, traversed back to front from the eye.
///
/// Every polygon and stroke piece is projected to window space (x, y in framebuffer pixels, z the
/// depth); a projective map keeps planes planar, so this is exact for perspective cameras too.
/// The tree splits polygons where they cross a splitting plane — D through the body, faces that
/// overlap cyclically — and cuts line pieces the same way, so a line behind a face is painted
/// before the face and covered exactly where the face hides it, and a translucent face is
/// blended over exactly what lies behind it. Pieces lying in a splitting plane (an edge on its
/// face, the section curve on D) are painted after that plane's faces.
///
/// Splitters are chosen among the largest faces left (with a few others) by the fewest splits,
/// so a large face such as D is cut by the small ones' planes rarely.

#include "rotviz/render/vector/draw_list.hpp"
#include "rotviz/render/vector/vector_scene.hpp"

namespace rotviz::render::vector {

struct HsrStats {
  std::size_t polygons_in = 0, fragments_out = 0;  ///< faces given, fills painted (before merging)
  std::size_t lines_in = 0, lines_out = 0;          ///< straight pieces given (after dashing), painted
};

/// The scene in painting order. Polygons facing away from the eye are kept (a translucent
/// body's far wall shows through); culling closed surfaces is the caller's choice.
DrawList hidden_surface_removal(const VectorScene& scene, HsrStats* stats = nullptr);

}  // namespace rotviz::render::vector

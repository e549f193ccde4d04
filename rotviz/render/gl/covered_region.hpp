// SPDX-License-Identifier: MIT
#pragma once
/// The framebuffer rectangle that a figure's triangles can touch, so the renderer resolves only
/// that part of its multisampled framebuffer; every pixel outside it is background
/// (rotviz/render/gl/renderer.cpp).
///
/// Conservative: the bounding box of the projected vertices contains every projected triangle
/// as long as each vertex lies in front of the eye (clip w > 0; a projective map keeps a
/// segment between two such points a segment), and clipping only removes parts of triangles.
/// Rasterisation touches a pixel only where a triangle covers one of its sample points, so the
/// box rounded outwards to whole pixels holds every touched pixel; `margin_px` more absorbs the
/// difference between this float arithmetic and the rasteriser's fixed-point snapping.
/// When a vertex is at or behind the eye, or not finite, the whole framebuffer is returned.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/gl/meshes.hpp"

namespace rotviz::render::gl {

/// Pixels [x, x + width) × [y, y + height) in GL window coordinates (origin bottom left, y up).
struct WindowRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const WindowRect&) const = default;
};

/// The pixels of a `width` × `height` framebuffer that the triangles of `meshes`, drawn with
/// `view_projection` over the whole framebuffer, can touch, grown by `margin_px` and clipped to
/// the framebuffer. Empty when no mesh has a triangle. Vertices of a mesh without triangles
/// are ignored; the others all count, referenced by an index or not.
WindowRect covered_region(std::span<const TriangleMesh* const> meshes, const glm::mat4& view_projection, int width,
                          int height, int margin_px);

/// The same pixels, tighter: the `cell_px` × `cell_px` cells of the framebuffer (counted from its
/// bottom-left corner, clipped to it) that some triangle of `meshes`, grown by `margin_px` in x
/// and y, overlaps — one rectangle per run of such cells in a row of cells, bottom row first.
/// A figure's long diagonal lines and round disc leave much of their bounding box untouched,
/// which the box resolves for nothing. Each triangle is cut by the band of each cell row
/// (grown by the margin), exactly, in float, so the cells hold every pixel covered_region
/// holds that a triangle can touch. The whole framebuffer when a vertex is at or behind the
/// eye or not finite; empty when no mesh has a triangle.
std::vector<WindowRect> covered_cells(std::span<const TriangleMesh* const> meshes, const glm::mat4& view_projection,
                                      int width, int height, int margin_px, int cell_px);

}  // namespace rotviz::render::gl

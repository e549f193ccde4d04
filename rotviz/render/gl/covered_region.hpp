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

}  // namespace rotviz::render::gl

// SPDX-License-Identifier: MIT
#pragma once
/// Translucent triangles in exact back-to-front order: the BSP tree the vector backend layers
/// by (rotviz/render/figure/bsp.hpp), built over the translucent bodies and D in window space,
/// cuts every triangle where it crosses another's plane and paints the pieces far to near. The
/// renderer draws the result once, with plain premultiplied blending and MSAA: exact wherever
/// translucent surfaces cross, and faces lying in one plane (a body's face on its ghost's) are
/// painted in the figure's order — the same on every frame, so they cannot shimmer.
///
/// A triangle's pieces take its attributes interpolated perspective-correctly at the cut, so
/// the GL shades them as it shades the whole triangle. Back faces (the normal turned away
/// from the eye: the far walls of a glass body) get alpha × back_alpha here, on the CPU.

#include <cstddef>
#include <span>

#include "rotviz/render/figure/camera.hpp"
#include "rotviz/render/gl/meshes.hpp"

namespace rotviz::render::gl {

/// A translucent mesh and the factor on its back faces' alpha (1: open, both sides alike).
struct TranslucentPart {
  const TriangleMesh* mesh;
  float back_alpha;
};

struct TranslucentOrderStats {
  std::size_t triangles_in = 0;   ///< triangles given (edge-on ones, covering nothing, dropped)
  std::size_t triangles_out = 0;  ///< triangles painted, after the tree's cuts
};

/// Every triangle of `parts`, cut and ordered back to front for `camera`.
TriangleMesh back_to_front(std::span<const TranslucentPart> parts, const figure::Camera& camera,
                           TranslucentOrderStats* stats = nullptr);

}  // namespace rotviz::render::gl

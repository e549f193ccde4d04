// SPDX-License-Identifier: MIT
#pragma once
/// The adapter from today's Figure (rotviz/render/figure/figure.hpp: lit triangle meshes, a
/// camera, label anchors) to the vector backend's VectorScene, until the Figure holds semantic
/// primitives (segments, arrows, arcs as such) and the adapter maps them to strokes.
///
/// What it does to the meshes, so that the file shows what the PNG shows:
/// - lights every vertex as rotviz/render/gl/shaders/mesh.frag does (ambient + Lambert + a
///   faint highlight, two-sided) and gives each face the mean of its vertices' colours;
/// - drops the back faces of closed opaque surfaces (hidden by their front faces anyway) and
///   gives the translucent bodies' back faces alpha × 0.4, as translucent_in_draw_order does;
/// - merges coplanar neighbours of one colour (a box face, D's triangulated disc) into one
///   polygon each, so no hairline seam runs through a flat face;
/// - places the labels with the PNG's placement (rotviz/render/figure/labels.hpp) and the
///   PNG's font metrics (DejaVu Sans, sized as ImGui sizes it).

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/vector/vector_scene.hpp"

namespace rotviz::render::vector {

VectorScene vector_scene(const Figure& figure);

}  // namespace rotviz::render::vector

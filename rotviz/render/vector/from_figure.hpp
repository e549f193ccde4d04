// SPDX-License-Identifier: MIT
#pragma once
/// The adapter from the Figure's semantic primitives (rotviz/render/figure/primitives.hpp) to
/// the vector backend's VectorScene, so that the file shows what the PNG shows:
/// - lines, arcs and arrow shafts become strokes of their pixel width (round caps and joins,
///   as the raster backend's tubes end in half spheres); dashes are cut centred on each line,
///   as the raster backend cuts them; arrowheads, arc heads and dots become filled polygons
///   facing the eye (the picture of a cone, a sphere);
/// - surfaces are lit as rotviz/render/gl/shaders/mesh.frag lights them (ambient + Lambert + a
///   faint highlight, two-sided), each triangle the mean of its corners; closed opaque
///   surfaces lose their back faces (always hidden), translucent ones keep them at
///   alpha × back_alpha; coplanar neighbours of one colour merge into one polygon, so no
///   hairline seam runs through a flat face;
/// - the disc D is one polygon of 128 rim points with its alpha;
/// - labels are placed by the figure's placement (place_figure_labels) with the PNG's font
///   metrics (DejaVu Sans, sized as ImGui sizes it).

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/vector/vector_scene.hpp"

namespace rotviz::render::vector {

VectorScene vector_scene(const figure::Figure& figure);

}  // namespace rotviz::render::vector

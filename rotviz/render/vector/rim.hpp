// SPDX-License-Identifier: MIT
#pragma once
/// A transparent figure's rim in the vector files, as the PNG has it (rotviz/render/image/outline.hpp):
/// a figure without a background of its own keeps its dark lines visible on a dark slide and its
/// light ones on a light slide. The rim is the picture's items again, each grown by the rim's
/// width on every side and painted in the theme's background colour under the picture: inside a
/// face the face covers it, and a translucent face's rim is as translucent as the face.

#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/vector/draw_list.hpp"

namespace rotviz::render::vector {

/// The PNG's rim (rotviz/render/gl/renderer.cpp), in output pixels.
inline constexpr double kRimOutputPx = 1.5;

/// `items` as their rim `rim_px` wide (draw-list pixels) in `background`: paint it first.
std::vector<DrawItem> rim_items(const std::vector<DrawItem>& items, glm::vec3 background, double rim_px);

}  // namespace rotviz::render::vector

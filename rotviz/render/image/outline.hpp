// SPDX-License-Identifier: MIT
#pragma once
/// The outline of a transparent figure (`--transparent`, for slides): a figure with no background of its own must
/// show its dark lines on a dark slide and its light ones on a light slide. Every pixel gets,
/// beneath it, the halo colour with the opacity its neighbourhood has more than it (max alpha
/// within `radius_px` minus its own): a rim around lines and text where they meet the empty
/// background or a translucent face, and nothing inside a uniform face, so faces keep their
/// look on any slide. Straight alpha in and out.

#include <array>

#include "rotviz/render/image/image.hpp"

namespace rotviz::render::image {

/// Composites `image` over its own outline of `color` (display sRGB in [0, 1]); radius ≥ 0.
void add_outline(Image& image, std::array<float, 3> color, float radius_px);

}  // namespace rotviz::render::image

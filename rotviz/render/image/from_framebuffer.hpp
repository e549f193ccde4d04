// SPDX-License-Identifier: MIT
#pragma once
/// What pixels read back from a framebuffer need to become an Image (CPU only, no GL): rows
/// bottom first to top first, and premultiplied alpha to straight alpha.

#include <cstdint>
#include <vector>

#include "rotviz/render/image/image.hpp"

namespace rotviz::render::image {

/// Reverses the order of `image`'s rows in place; `row` is scratch memory for one row (kept by
/// the caller across frames: no allocation per frame).
void flip_rows(Image& image, std::vector<std::uint8_t>& row);

/// Premultiplied → straight alpha, rounded to nearest; pixels of alpha 0 or 255 are kept.
void unpremultiply(Image& image);

}  // namespace rotviz::render::image

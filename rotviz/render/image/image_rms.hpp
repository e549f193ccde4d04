// SPDX-License-Identifier: MIT
#pragma once
/// The RMS difference of two images, as matplotlib's compare_images (and so pytest-mpl's `tol`)
/// computes it, so that a tolerance carries over from a matplotlib project:
///   RMS = sqrt(mean over every pixel and channel of (expected − actual)²), on the 0–255 scale,
/// over R, G, B when both images are fully opaque (matplotlib drops an all-255 alpha channel) and
/// over R, G, B, A otherwise. Unlike compare_images' pixel distance, transparent pixels are not
/// special here: matplotlib does not treat them so.

#include "rotviz/render/image/image.hpp"

namespace rotviz::render::image {

/// Requires both images to have the same size (throws ImageSizeMismatch otherwise).
double rms_difference(const Image& expected, const Image& actual);

}  // namespace rotviz::render::image

// SPDX-License-Identifier: MIT
#pragma once
/// Comparing a rendered image with its golden (`rotviz diff`, the golden tests): decoded pixels, never
/// PNG bytes, so an encoder change or a different zlib never fails a test.
///
/// The distance of a pixel is max over R, G, B, A of |expected − actual| (0–255). Where both
/// pixels are fully transparent (α = 0) the distance is 0: their colour is invisible and not
/// meaningful (straight alpha). A pixel is "over" when its distance exceeds max_delta. The images
/// are within tolerance when pixels_over ≤ max_share · pixel count.

#include <cstddef>
#include <stdexcept>

#include "rotviz/render/image/image.hpp"

namespace rotviz::render::image {

/// The two images do not have the same width and height; what() gives both sizes.
class ImageSizeMismatch : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct CompareTolerance {
  int max_delta = 0;        ///< 0–255: per-channel levels a pixel may differ by and not count
  double max_share = 0.0;   ///< 0–1: share of all pixels that may be over max_delta
};

struct CompareResult {
  bool identical = false;         ///< every pixel distance is 0 (so also within any tolerance)
  bool within_tolerance = false;  ///< pixels_over ≤ max_share · width · height
  int max_delta_seen = 0;         ///< the largest pixel distance, 0–255
  std::size_t pixels_over = 0;    ///< pixels whose distance exceeds max_delta
  double share = 0.0;             ///< pixels_over / (width · height)
  int width = 0;
  int height = 0;
};

/// Throws ImageSizeMismatch if the sizes differ, std::invalid_argument for a tolerance out of
/// range. Exact equality of the buffers is checked first (one memcmp).
CompareResult compare_images(const Image& expected, const Image& actual, CompareTolerance tolerance = {});

/// A picture of where the images differ, opaque, the size of the inputs:
///   - a faded copy of `expected` (its luminance composited over white, mapped to light greys
///     190–250), so the figure is recognisable but no colour of its own competes with the marks;
///   - pixels over max_delta in pure magenta (255, 0, 255), with a pale-magenta halo 3 px
///     around them so that a single pixel is still visible when the image is viewed scaled down;
///   - pixels that differ but by at most max_delta in orange (255, 150, 0): within tolerance,
///     shown so the user sees where the renderer is not deterministic.
/// Throws ImageSizeMismatch if the sizes differ.
Image make_diff_image(const Image& expected, const Image& actual, int max_delta);

}  // namespace rotviz::render::image

// SPDX-License-Identifier: MIT
// The RMS difference of two images, matplotlib's definition (see image_rms.hpp).
#include "rotviz/render/image/image_rms.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "rotviz/render/image/compare.hpp"

namespace rotviz::render::image {
namespace {

bool opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

}  // namespace

double rms_difference(const Image& expected, const Image& actual) {
  if (expected.width != actual.width || expected.height != actual.height) {
    throw ImageSizeMismatch("the images have different sizes: " + std::to_string(expected.width) + "x" +
                            std::to_string(expected.height) + " and " + std::to_string(actual.width) + "x" +
                            std::to_string(actual.height));
  }
  const std::size_t pixels = expected.pixel_count();
  if (pixels == 0) return 0.0;
  const int channels = opaque(expected) && opaque(actual) ? 3 : 4;
  // Integers: a sum of squares of at most 8192² · 4 · 255² fits in 64 bits with room to spare.
  std::uint64_t sum = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const std::uint8_t* e = expected.rgba.data() + p * 4;
    const std::uint8_t* a = actual.rgba.data() + p * 4;
    for (int c = 0; c < channels; ++c) {
      const int d = static_cast<int>(e[c]) - static_cast<int>(a[c]);
      sum += static_cast<std::uint64_t>(d * d);
    }
  }
  return std::sqrt(static_cast<double>(sum) / static_cast<double>(pixels * static_cast<std::size_t>(channels)));
}

}  // namespace rotviz::render::image

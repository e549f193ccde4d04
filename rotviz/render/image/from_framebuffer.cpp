// SPDX-License-Identifier: MIT
#include "rotviz/render/image/from_framebuffer.hpp"

#include <algorithm>
#include <cstddef>

namespace rotviz::render::image {

void flip_rows(Image& image, std::vector<std::uint8_t>& row) {
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  row.resize(row_bytes);
  for (int y = 0; y < image.height / 2; ++y) {
    std::uint8_t* top = image.rgba.data() + static_cast<std::size_t>(y) * row_bytes;
    std::uint8_t* bottom = image.rgba.data() + static_cast<std::size_t>(image.height - 1 - y) * row_bytes;
    std::copy_n(top, row_bytes, row.data());
    std::copy_n(bottom, row_bytes, top);
    std::copy_n(row.data(), row_bytes, bottom);
  }
}

void unpremultiply(Image& image) {
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const unsigned a = image.rgba[i + 3];
    if (a == 0 || a == 255) continue;
    for (int c = 0; c < 3; ++c)
      image.rgba[i + c] = static_cast<std::uint8_t>(std::min(255u, (image.rgba[i + c] * 255u + a / 2) / a));
  }
}

}  // namespace rotviz::render::image

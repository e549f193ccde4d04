// SPDX-License-Identifier: MIT
#pragma once
/// An 8-bit RGBA image in memory, rows top to bottom, straight (not premultiplied) alpha.
/// The one pixel container shared by readback, downsampling, PNG I/O and comparison.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotviz::render::image {

/// The largest width or height rotviz renders, encodes or decodes (8192×8192:
/// a bound on memory). An 8192² RGBA image is 256 MiB; the PNG encoder needs about as much again.
inline constexpr int kMaxImageSide = 8192;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, row 0 is the top row.

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }

  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }

  /// Same size and the same bytes (colour of fully transparent pixels included).
  friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace rotviz::render::image

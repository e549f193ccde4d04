// SPDX-License-Identifier: MIT
#pragma once
/// Counting seams in a rasterised vector figure: faint lines one or two pixels wide where a
/// viewer anti-aliased the shared edge of two pieces of one face twice (a cut the BSP made, filled
/// as two paths). Reads binary PPM (pdftoppm -ppm, gs -sDEVICE=ppmraw).
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace rotviz::test {

struct Rgb8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

/// A P6 file with maxval 255; an empty image when it is not one.
inline Rgb8 read_ppm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  auto field = [&in](auto& v) {  // skipping "# …" comment lines (Ghostscript writes one)
    while (in >> std::ws && in.peek() == '#') in.ignore(1 << 20, '\n');
    in >> v;
  };
  field(magic), field(w), field(h), field(maxval);
  in.get();
  Rgb8 img;
  if (magic != "P6" || maxval != 255 || w <= 0 || h <= 0) return img;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  if (!in.read(reinterpret_cast<char*>(img.rgb.data()), static_cast<std::streamsize>(img.rgb.size()))) return {};
  img.width = w;
  img.height = h;
  return img;
}

/// Pixels on a seam: a run of one or two pixels (across x or y) whose two flanks agree within
/// one level in every channel, while the run differs from them, all in the same direction, by 2
/// to 24 levels. Flat-shaded faces are even inside, so what is left is such a ridge: a real
/// edge is a step (flanks differ), a stroke is several pixels wide at 600 dpi, and a glyph or a
/// line is far more than 24 levels off its background.
inline int seam_pixels(const Rgb8& img) {
  std::vector<std::uint8_t> hit(static_cast<std::size_t>(img.width) * img.height, 0);
  auto ridge = [&](int x, int y, int dx, int dy, int run) {
    const int ax = x - dx, ay = y - dy, bx = x + run * dx, by = y + run * dy;
    if (ax < 0 || ay < 0 || bx >= img.width || by >= img.height) return false;
    const std::uint8_t *a = img.at(ax, ay), *b = img.at(bx, by);
    for (int c = 0; c < 3; ++c)
      if (std::abs(a[c] - b[c]) > 1) return false;
    int sign = 0, peak = 0;
    for (int k = 0; k < run; ++k) {
      const std::uint8_t* p = img.at(x + k * dx, y + k * dy);
      int dev = 0;  // the largest deviation of the three channels, signed
      for (int c = 0; c < 3; ++c) {
        const int d = p[c] - (a[c] + b[c]) / 2;
        if (std::abs(d) > std::abs(dev)) dev = d;
      }
      if (std::abs(dev) < 2 || std::abs(dev) > 24) return false;
      const int s = dev > 0 ? 1 : -1;
      if (sign != 0 && s != sign) return false;
      sign = s;
      peak = std::max(peak, std::abs(dev));
    }
    return peak >= 2;
  };
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}})
        for (int run = 1; run <= 2; ++run)
          if (ridge(x, y, dx, dy, run))
            for (int k = 0; k < run; ++k) hit[static_cast<std::size_t>(y + k * dy) * img.width + x + k * dx] = 1;
  int n = 0;
  for (std::uint8_t h : hit) n += h;
  return n;
}

}  // namespace rotviz::test

// SPDX-License-Identifier: MIT
#include "rotviz/render/image/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace rotviz::render::image {

namespace {

void check_sizes(const Image& expected, const Image& actual) {
  if (expected.width != actual.width || expected.height != actual.height)
    throw ImageSizeMismatch("image sizes differ: expected " + std::to_string(expected.width) + "x" +
                            std::to_string(expected.height) + ", actual " + std::to_string(actual.width) + "x" +
                            std::to_string(actual.height));
  if (expected.rgba.size() != expected.pixel_count() * 4 || actual.rgba.size() != actual.pixel_count() * 4)
    throw std::invalid_argument("compare: Image buffer size does not match width * height * 4");
}

int pixel_distance(const std::uint8_t* e, const std::uint8_t* a) {
  if (e[3] == 0 && a[3] == 0) return 0;
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int{e[c]} - int{a[c]}));
  return d;
}

}  // namespace

CompareResult compare_images(const Image& expected, const Image& actual, CompareTolerance tolerance) {
  check_sizes(expected, actual);
  if (tolerance.max_delta < 0 || tolerance.max_delta > 255)
    throw std::invalid_argument("compare: max_delta must be in 0..255");
  if (!(tolerance.max_share >= 0.0 && tolerance.max_share <= 1.0))
    throw std::invalid_argument("compare: max_share must be in 0..1");

  CompareResult r;
  r.width = expected.width;
  r.height = expected.height;
  if (expected.rgba == actual.rgba) {
    r.identical = r.within_tolerance = true;
    return r;
  }
  const std::size_t n = expected.pixel_count();
  for (std::size_t i = 0; i < n; ++i) {
    const int d = pixel_distance(&expected.rgba[i * 4], &actual.rgba[i * 4]);
    r.max_delta_seen = std::max(r.max_delta_seen, d);
    if (d > tolerance.max_delta) ++r.pixels_over;
  }
  r.identical = r.max_delta_seen == 0;
  r.share = n == 0 ? 0.0 : static_cast<double>(r.pixels_over) / static_cast<double>(n);
  // Compare counts, not shares, so that "0 pixels" is exact and max_share = 1 admits everything.
  r.within_tolerance = static_cast<double>(r.pixels_over) <= tolerance.max_share * static_cast<double>(n);
  return r;
}

Image make_diff_image(const Image& expected, const Image& actual, int max_delta) {
  check_sizes(expected, actual);
  const int w = expected.width;
  const int h = expected.height;
  Image out(w, h);
  std::vector<std::uint8_t> over(expected.pixel_count(), 0);  // 0 same, 1 within, 2 over
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      const int d = pixel_distance(e, actual.pixel(x, y));
      over[static_cast<std::size_t>(y) * w + x] = d == 0 ? 0 : (d > max_delta ? 2 : 1);
      // Faded base: Rec. 709 luma of expected over white, squeezed into 190..250.
      const double a = e[3] / 255.0;
      const double luma = 0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2];
      const double on_white = a * luma + (1.0 - a) * 255.0;
      const auto g = static_cast<std::uint8_t>(std::lround(190.0 + on_white * (60.0 / 255.0)));
      std::uint8_t* o = out.pixel(x, y);
      o[0] = o[1] = o[2] = g;
      o[3] = 255;
    }
  }
  // Halo: pale magenta within 3 px (Chebyshev) of an over pixel, then the marks on top.
  constexpr int kHalo = 3;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (over[static_cast<std::size_t>(y) * w + x] != 2) continue;
      for (int yy = std::max(0, y - kHalo); yy <= std::min(h - 1, y + kHalo); ++yy)
        for (int xx = std::max(0, x - kHalo); xx <= std::min(w - 1, x + kHalo); ++xx) {
          std::uint8_t* o = out.pixel(xx, yy);
          o[0] = 255, o[1] = 170, o[2] = 255;
        }
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t m = over[static_cast<std::size_t>(y) * w + x];
      std::uint8_t* o = out.pixel(x, y);
      if (m == 2) o[0] = 255, o[1] = 0, o[2] = 255;
      else if (m == 1) o[0] = 255, o[1] = 150, o[2] = 0;
    }
  }
  return out;
}

}  // namespace rotviz::render::image

// SPDX-License-Identifier: MIT
#include "rotviz/render/image/downsample.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotviz::render::image {

double srgb_to_linear(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }

double linear_to_srgb(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

namespace {

struct SrgbTables {
  std::array<float, 256> to_linear;
  /// threshold[v] = linear value of the midpoint between sRGB levels v and v+1: a linear value
  /// l encodes to the number of thresholds ≤ l, which is round(255 · linear_to_srgb(l)).
  std::array<float, 255> threshold;
};

const SrgbTables& tables() {
  static const SrgbTables t = [] {
    SrgbTables s{};
    for (int v = 0; v < 256; ++v) s.to_linear[v] = static_cast<float>(srgb_to_linear(v / 255.0));
    for (int v = 0; v < 255; ++v) s.threshold[v] = static_cast<float>(srgb_to_linear((v + 0.5) / 255.0));
    return s;
  }();
  return t;
}

std::uint8_t encode(const SrgbTables& t, float linear) {
  return static_cast<std::uint8_t>(std::upper_bound(t.threshold.begin(), t.threshold.end(), linear) -
                                   t.threshold.begin());
}

}  // namespace

Image downsample_box_linear(const Image& image, int factor) {
  if (factor < 1) throw std::invalid_argument("downsample factor must be at least 1, got " + std::to_string(factor));
  if (image.width % factor != 0 || image.height % factor != 0)
    throw std::invalid_argument("downsample: " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " is not divisible by the factor " + std::to_string(factor));
  if (factor == 1) return image;

  const SrgbTables& t = tables();
  const int out_w = image.width / factor;
  const int out_h = image.height / factor;
  Image out(out_w, out_h);
  const float n = static_cast<float>(factor * factor);
  // One output row at a time: sums for a row of blocks, accumulated over `factor` input rows.
  std::vector<float> sum(static_cast<std::size_t>(out_w) * 4);
  for (int oy = 0; oy < out_h; ++oy) {
    std::fill(sum.begin(), sum.end(), 0.0f);
    for (int dy = 0; dy < factor; ++dy) {
      const std::uint8_t* p = image.pixel(0, oy * factor + dy);
      for (int ox = 0; ox < out_w; ++ox) {
        float* s = &sum[static_cast<std::size_t>(ox) * 4];
        for (int dx = 0; dx < factor; ++dx, p += 4) {
          const float a = p[3] * (1.0f / 255.0f);
          s[0] += a * t.to_linear[p[0]];
          s[1] += a * t.to_linear[p[1]];
          s[2] += a * t.to_linear[p[2]];
          s[3] += a;
        }
      }
    }
    std::uint8_t* q = out.pixel(0, oy);
    for (int ox = 0; ox < out_w; ++ox, q += 4) {
      const float* s = &sum[static_cast<std::size_t>(ox) * 4];
      if (s[3] <= 0.0f) {
        q[0] = q[1] = q[2] = q[3] = 0;
        continue;
      }
      const float inv = 1.0f / s[3];
      q[0] = encode(t, s[0] * inv);
      q[1] = encode(t, s[1] * inv);
      q[2] = encode(t, s[2] * inv);
      q[3] = static_cast<std::uint8_t>(std::lround(s[3] * 255.0f / n));
    }
  }
  return out;
}

}  // namespace rotviz::render::image

// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/label_contrast.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/gl/gl.hpp"

namespace rotviz::render::gl {

namespace {

/// Per pixel of the box: did the text change it (by more than the anti-aliasing's faintest rim)?
std::vector<char> glyph_mask(const BoxPixels& before, const BoxPixels& after) {
  const int w = before.w(), h = before.h();
  std::vector<char> glyph(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t *p = before.at(x, y), *q = after.at(x, y);
      glyph[static_cast<std::size_t>(y) * w + x] =
          std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) + std::abs(p[3] - q[3]) > 24;
    }
  return glyph;
}

/// True when a glyph pixel lies within `r` of (x, y).
bool near_glyph(const std::vector<char>& glyph, int w, int h, int x, int y, int r) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < w && ny < h && dx * dx + dy * dy <= r * r && glyph[static_cast<std::size_t>(ny) * w + nx])
        return true;
    }
  return false;
}

}  // namespace

BoxPixels read_box(const figure::Rect& box, int width, int height) {
  BoxPixels b;
  b.x0 = std::clamp(static_cast<int>(std::floor(box.min.x)), 0, width);
  b.x1 = std::clamp(static_cast<int>(std::ceil(box.max.x)), 0, width);
  b.y0 = std::clamp(static_cast<int>(std::floor(box.min.y)), 0, height);
  b.y1 = std::clamp(static_cast<int>(std::ceil(box.max.y)), 0, height);
  if (b.w() <= 0 || b.h() <= 0) return b;
  b.px.resize(static_cast<std::size_t>(b.w()) * static_cast<std::size_t>(b.h()) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(b.x0, height - b.y1, b.w(), b.h(), GL_RGBA, GL_UNSIGNED_BYTE, b.px.data());
  return b;
}

std::optional<double> label_contrast(const BoxPixels& before, const BoxPixels& after, glm::vec3 ink, glm::vec3 background,
                                     float halo_px) {
  const int w = before.w(), h = before.h();
  if (w <= 0 || h <= 0) return std::nullopt;
  const std::vector<char> glyph = glyph_mask(before, after);
  const int r = std::max(1, static_cast<int>(std::lround(halo_px)));
  double sum = 0.0;
  std::size_t n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (glyph[static_cast<std::size_t>(y) * w + x] || !near_glyph(glyph, w, h, x, y, r)) continue;
      const std::uint8_t* p = before.at(x, y);
      const float a = static_cast<float>(p[3]) / 255.0f;
      const glm::vec3 c = glm::vec3(p[0], p[1], p[2]) / 255.0f + (1.0f - a) * background;
      sum += figure::relative_luminance(glm::clamp(c, 0.0f, 1.0f));
      ++n;
    }
  if (n == 0) return std::nullopt;
  const double l_bg = sum / static_cast<double>(n);
  const double l_text = figure::relative_luminance(ink);
  return (std::max(l_bg, l_text) + 0.05) / (std::min(l_bg, l_text) + 0.05);
}

}  // namespace rotviz::render::gl
